#include "transport/link_listener.h"

#include <QHostAddress>
#include <QTcpServer>
#include <QTcpSocket>
#include <algorithm>
#include <chrono>
#include <deque>
#include <thread>

#include "common/error.h"
#include "common/message_text.h"
#include "link/frame.h"
#include "link/messages.h"
#include "transport/link_address.h"
#include "transport/pseudo_terminal.h"
#include "transport/pty_master_link.h"
#include "transport/tcp_link.h"

namespace trajlab {

class Listener::Source {
 public:
  virtual ~Source() = default;
  virtual std::string address() const = 0;
  virtual std::unique_ptr<ByteLink> accept(int waitMs) = 0;
};

namespace {

// --- TCP: a server, its one host's link, and the hosts turned away meanwhile ---

// How long a host that comes while another is served is held before it is turned away [ms]: a
// host that connects right after the previous one left (its close not yet seen here) is served.
constexpr auto kTurnAwayGrace = std::chrono::milliseconds(500);
// Hosts held so at most; more are turned away at once (the listener's memory is bounded).
constexpr std::size_t kMaxWaitingHosts = 8;

// The server and the link it handed out, shared by the listener and that link.
struct TcpServerState {
  using Clock = std::chrono::steady_clock;
  struct Waiting {
    std::unique_ptr<QTcpSocket> socket;
    Clock::time_point since;  // when it was taken from the server
  };

  QTcpServer server;
  const ByteLink* current = nullptr;  // the open link handed out, if any
  std::deque<Waiting> waiting;        // hosts that came while `current` was open, oldest first

  // Takes the server's new connections into `waiting`, waiting up to `waitMs` [ms] for one.
  void collect(int waitMs) {
    if (!server.hasPendingConnections()) server.waitForNewConnection(std::max(waitMs, 0));
    while (QTcpSocket* socket = server.nextPendingConnection()) {
      socket->setParent(nullptr);  // owned here, not by the server
      waiting.push_back({std::unique_ptr<QTcpSocket>(socket), Clock::now()});
    }
  }

  // Closes the waiting hosts held longer than kTurnAwayGrace (or beyond kMaxWaitingHosts),
  // collecting new ones for up to `waitMs` [ms] first.
  void turnAway(int waitMs) {
    collect(waitMs);
    while (!waiting.empty() && (waiting.size() > kMaxWaitingHosts ||
                                Clock::now() - waiting.front().since > kTurnAwayGrace)) {
      // Told why first (a NAK the host tells from a peer that only closes), then closed.
      static const std::vector<std::uint8_t> notice =
          encodeFrame({MessageType::Nak, 0, encodePayload(kAnotherHostServed)});
      waiting.front().socket->write(reinterpret_cast<const char*>(notice.data()),
                                    static_cast<qint64>(notice.size()));
      waiting.front().socket->flush();
      waiting.front().socket->close();
      waiting.pop_front();
    }
  }

  // The host that has waited longest, else the next to connect within `waitMs` [ms]; null when
  // none came.
  std::unique_ptr<QTcpSocket> next(int waitMs) {
    if (waiting.empty()) collect(waitMs);
    if (waiting.empty()) return nullptr;
    std::unique_ptr<QTcpSocket> socket = std::move(waiting.front().socket);
    waiting.pop_front();
    return socket;
  }
};

// A host's link that, while open, turns the other hosts away on every call.
class ServedTcpLink : public ByteLink {
 public:
  ServedTcpLink(std::unique_ptr<TcpLink> link, std::shared_ptr<TcpServerState> state)
      : link_(std::move(link)), state_(std::move(state)) {
    state_->current = this;
  }
  ~ServedTcpLink() override { close(); }

  std::string name() const override { return link_->name(); }

  void write(std::span<const std::uint8_t> bytes) override {
    serve([&] { link_->write(bytes); });
  }

  std::vector<std::uint8_t> read(int waitMs) override {
    std::vector<std::uint8_t> bytes;
    serve([&] { bytes = link_->read(waitMs); });
    return bytes;
  }

  void close() override {
    release();
    link_->close();
  }

 private:
  // Runs `call` on the link; a link that found its peer gone no longer holds the listener.
  template <class Call>
  void serve(Call call) {
    if (state_->current == this) state_->turnAway(0);
    try {
      call();
    } catch (const LinkClosed&) {
      release();
      throw;
    }
  }

  void release() {
    if (state_->current == this) state_->current = nullptr;
  }

  std::unique_ptr<TcpLink> link_;
  std::shared_ptr<TcpServerState> state_;
};

std::string tcpText(QHostAddress host, quint16 port) {
  bool isIpv4 = false;
  const quint32 ipv4 = host.toIPv4Address(&isIpv4);
  if (isIpv4) host = QHostAddress(ipv4);  // ::ffff:127.0.0.1 → 127.0.0.1
  LinkAddress address;
  address.host = host.toString().toStdString();
  address.port = port;
  return address.text();
}

class TcpSource : public Listener::Source {
 public:
  explicit TcpSource(const std::string& text) : state_(std::make_shared<TcpServerState>()) {
    const LinkAddress address = parseLinkAddress(text, AddressUse::Listen);
    const std::string fail = "cannot listen on " + address.text() + ": ";
    if (address.kind != LinkKind::Tcp)
      throw Error(fail + "a listener takes tcp://HOST:PORT (or opens a pseudo-terminal)");
    const QHostAddress host = address.host == "localhost"
                                  ? QHostAddress(QHostAddress::LocalHost)
                                  : QHostAddress(QString::fromStdString(address.host));
    if (host.isNull())
      throw Error(fail + "host \"" + printable(address.host) +
                  "\" must be localhost or an IP address");
    if (!state_->server.listen(host, address.port))
      throw Error(fail + state_->server.errorString().toStdString());
  }
  ~TcpSource() override { state_->server.close(); }

  std::string address() const override {
    return tcpText(state_->server.serverAddress(), state_->server.serverPort());
  }

  std::unique_ptr<ByteLink> accept(int waitMs) override {
    if (state_->current != nullptr) {
      state_->turnAway(waitMs);
      return nullptr;
    }
    std::unique_ptr<QTcpSocket> socket = state_->next(waitMs);
    if (!socket) return nullptr;
    const std::string name = tcpText(socket->peerAddress(), socket->peerPort());
    auto link =
        std::make_unique<ServedTcpLink>(std::make_unique<TcpLink>(std::move(socket), name), state_);
    state_->turnAway(0);  // hosts that came together with this one wait their grace, then go
    return link;
  }

 private:
  std::shared_ptr<TcpServerState> state_;
};

// --- pty: one pair, one link over its master at a time ---

class PtySource : public Listener::Source {
 public:
  PtySource() : pty_(PseudoTerminal::open()) {}

  std::string address() const override { return pty_->slavePath(); }

  std::unique_ptr<ByteLink> accept(int waitMs) override {
    if (!pty_->inUse()) return std::make_unique<PtyMasterLink>(pty_);
    std::this_thread::sleep_for(std::chrono::milliseconds(std::max(waitMs, 0)));
    return nullptr;
  }

 private:
  std::shared_ptr<PseudoTerminal> pty_;
};

}  // namespace

Listener Listener::listenTcp(const std::string& address) {
  return Listener(std::make_unique<TcpSource>(address));
}

Listener Listener::openPty() {
  return Listener(std::make_unique<PtySource>());
}

Listener::Listener(std::unique_ptr<Source> source) : source_(std::move(source)) {}
Listener::Listener(Listener&&) noexcept = default;
Listener& Listener::operator=(Listener&&) noexcept = default;
Listener::~Listener() = default;

std::string Listener::address() const {
  return source_->address();
}

std::unique_ptr<ByteLink> Listener::accept(int waitMs) {
  return source_->accept(waitMs);
}

}  // namespace trajlab
