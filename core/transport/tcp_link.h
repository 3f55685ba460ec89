#pragma once
// A ByteLink over a TCP connection (QTcpSocket, blocking calls only, TCP_NODELAY set). Works in
// any thread without a QCoreApplication or an event loop; the socket belongs to the thread that
// made it (connect or accept in the thread that uses the link).

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "link/byte_link.h"
#include "transport/link_address.h"

class QTcpSocket;

namespace trajlab {

// The longest a write waits for the system to take its bytes [ms]; what it has not taken stays
// queued and goes out during later reads and writes.
inline constexpr int kTcpWriteWaitMs = 20;

class TcpLink : public ByteLink {
 public:
  // Takes over a connected socket. `name` is what messages call the link ("tcp://127.0.0.1:4000").
  TcpLink(std::unique_ptr<QTcpSocket> socket, std::string name);
  ~TcpLink() override;

  std::string name() const override;

  // Throws LinkClosed "link tcp://127.0.0.1:4000 closed by the peer" (or ": Connection reset by
  // peer", or " is closed" after `close`).
  void write(std::span<const std::uint8_t> bytes) override;

  // The bytes that arrived, waiting up to `waitMs` [ms] for the first; bytes the peer sent before
  // it closed are read first, then LinkClosed is thrown.
  std::vector<std::uint8_t> read(int waitMs) override;

  void close() override;

 private:
  [[noreturn]] void throwClosed() const;

  std::unique_ptr<QTcpSocket> socket_;
  std::string name_;
  bool closed_ = false;  // `close` was called
};

// Connects to `address` (a TCP address, port ≥ 1) within `timeoutMs` [ms]: every address the host
// name resolves to is tried in turn. Throws Error "cannot connect to tcp://127.0.0.1:9: Connection
// refused" (Qt's reason; "Socket operation timed out"; the resolver's "Name or service not known").
// A host name is resolved with getaddrinfo, which does not heed `timeoutMs`.
std::unique_ptr<TcpLink> connectTcp(const LinkAddress& address, int timeoutMs);

}  // namespace trajlab
