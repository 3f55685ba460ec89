#include "transport/tcp_link.h"

#include <netdb.h>
#include <sys/socket.h>

#include <QHostAddress>
#include <QTcpSocket>
#include <algorithm>
#include <chrono>

#include "common/error.h"
#include "transport/deadline.h"

namespace trajlab {

namespace {

// The addresses `host` names, in the resolver's order (getaddrinfo, not QHostInfo: QHostInfo
// wants a QCoreApplication); none, with the resolver's reason in `why`, when it names none.
std::vector<QHostAddress> resolve(const std::string& host, std::string& why) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int code = getaddrinfo(host.c_str(), nullptr, &hints, &found); code != 0) {
    why = gai_strerror(code);
    return {};
  }
  std::vector<QHostAddress> addresses;
  for (const addrinfo* entry = found; entry != nullptr; entry = entry->ai_next) {
    const QHostAddress address(entry->ai_addr);
    if (std::find(addresses.begin(), addresses.end(), address) == addresses.end())
      addresses.push_back(address);
  }
  freeaddrinfo(found);
  return addresses;
}

}  // namespace

TcpLink::TcpLink(std::unique_ptr<QTcpSocket> socket, std::string name)
    : socket_(std::move(socket)), name_(std::move(name)) {
  socket_->setSocketOption(QAbstractSocket::LowDelayOption, 1);
  // Qt takes no more from the system than one read returns: a flooding peer is held back by TCP's
  // own flow control, not buffered here.
  socket_->setReadBufferSize(static_cast<qint64>(kMaxReadBytes));
}

TcpLink::~TcpLink() = default;

std::string TcpLink::name() const {
  return name_;
}

void TcpLink::throwClosed() const {
  if (closed_) throw LinkClosed("link " + name_ + " is closed");
  if (socket_->error() == QAbstractSocket::RemoteHostClosedError)
    throw LinkClosed("link " + name_ + " closed by the peer");
  throw LinkClosed("link " + name_ + " closed: " + socket_->errorString().toStdString());
}

// --- Writing: hand the bytes to Qt, then give the system a few ms to take them ---
void TcpLink::write(std::span<const std::uint8_t> bytes) {
  if (closed_ || socket_->state() != QAbstractSocket::ConnectedState) throwClosed();
  if (bytes.empty()) return;
  const auto unsent = static_cast<std::size_t>(socket_->bytesToWrite());
  requireReadingPeer(unsent + bytes.size(), name_);
  const auto size = static_cast<qint64>(bytes.size());
  if (socket_->write(reinterpret_cast<const char*>(bytes.data()), size) != size) throwClosed();
  // Bytes still queued from before: the peer is not keeping up, and waiting for it would only
  // slow this side down; they go out during later reads.
  const Clock::time_point deadline =
      Clock::now() + std::chrono::milliseconds(unsent > 0 ? 0 : kTcpWriteWaitMs);
  while (socket_->bytesToWrite() > 0 && socket_->state() == QAbstractSocket::ConnectedState) {
    const int left = msLeft(deadline);
    if (left == 0 || !socket_->waitForBytesWritten(left)) break;
  }
  if (socket_->state() != QAbstractSocket::ConnectedState) throwClosed();
}

// --- Reading: what Qt holds, else wait for more; the peer's last bytes come before the close ---
std::vector<std::uint8_t> TcpLink::read(int waitMs) {
  if (closed_) throwClosed();
  if (socket_->bytesAvailable() == 0 && socket_->state() == QAbstractSocket::ConnectedState)
    socket_->waitForReadyRead(std::max(waitMs, 0));
  if (socket_->bytesAvailable() > 0) {
    const QByteArray data = socket_->read(static_cast<qint64>(kMaxReadBytes));
    return std::vector<std::uint8_t>(data.begin(), data.end());
  }
  if (socket_->state() != QAbstractSocket::ConnectedState) throwClosed();
  return {};
}

void TcpLink::close() {
  if (closed_) return;
  closed_ = true;
  socket_->close();
}

// --- Connecting: each resolved address in turn, within one deadline ---
std::unique_ptr<TcpLink> connectTcp(const LinkAddress& address, int timeoutMs) {
  const std::string name = address.text();
  if (address.kind != LinkKind::Tcp) throw Error("cannot connect to " + name + ": not TCP");
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeoutMs);
  std::string why = "the host name gives no address";
  for (const QHostAddress& host : resolve(address.host, why)) {
    auto socket = std::make_unique<QTcpSocket>();
    socket->connectToHost(host, address.port);
    if (socket->waitForConnected(std::max(msLeft(deadline), 1)))
      return std::make_unique<TcpLink>(std::move(socket), name);
    why = socket->errorString().toStdString();
    if (msLeft(deadline) == 0) break;
  }
  throw Error("cannot connect to " + name + ": " + why);
}

}  // namespace trajlab
