#pragma once
// A byte link between the host and a controller, whatever carries it (TCP, a serial port, a
// pseudo-terminal, or memory in tests). The protocol code sees only this: frames are bytes that
// go in and come out. Implementations: core/transport (Qt Network, Qt SerialPort, POSIX pty) and
// tests' in-memory pairs. One thread uses a link at a time; every call returns within its wait.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/error.h"

namespace trajlab {

// Thrown when the link is closed (by the peer or an error): "link tcp://127.0.0.1:4000 closed by
// the peer". Other failures (cannot open, cannot write) are Error with the same naming.
class LinkClosed : public Error {
 public:
  using Error::Error;
};

// Bounds every link keeps, so that a peer that floods or stops reading cannot grow the memory of
// the program at the other end (host or controller).
// The most bytes one read returns [bytes]; the rest waits in the system's buffers for the next.
inline constexpr std::size_t kMaxReadBytes = 64 * 1024;
// The most bytes a link holds unsent [bytes]: a write beyond it means the peer has stopped
// reading, and the link counts as gone (LinkClosed "link tcp://127.0.0.1:4000 closed: the peer
// has not read 1048576 bytes" — a stalled or hostile peer, not a slow one: a 115 200-baud line
// takes that in 91 s).
inline constexpr std::size_t kMaxUnsentBytes = 1 << 20;

// Throws LinkClosed naming the link when `unsent` [bytes] exceeds kMaxUnsentBytes.
inline void requireReadingPeer(std::size_t unsent, const std::string& name) {
  if (unsent > kMaxUnsentBytes)
    throw LinkClosed("link " + name + " closed: the peer has not read " + std::to_string(unsent) +
                     " bytes");
}

class ByteLink {
 public:
  virtual ~ByteLink() = default;

  // What the link is, as the user wrote it: "tcp://127.0.0.1:4000", "serial:/dev/pts/3@500000".
  virtual std::string name() const = 0;

  // Queues `bytes` and pushes them out, waiting at most a few milliseconds for the system to take
  // them (a full socket buffer is the peer's problem, not a hang). Throws LinkClosed, also when
  // more than kMaxUnsentBytes would wait unsent (requireReadingPeer).
  virtual void write(std::span<const std::uint8_t> bytes) = 0;

  // The bytes that have arrived, at most kMaxReadBytes, waiting up to `waitMs` [ms] (0: do not
  // wait) for the first of them; empty when none came. Throws LinkClosed once the peer has gone and
  // nothing is left.
  virtual std::vector<std::uint8_t> read(int waitMs) = 0;

  // Closes the link; later calls throw LinkClosed. Closing twice is harmless.
  virtual void close() = 0;
};

}  // namespace trajlab
