#pragma once
// A byte link between the host and a controller, whatever carries it (TCP, a serial port, a
// pseudo-terminal, or memory in tests). The protocol code sees only this: frames are bytes that
// go in and come out. Implementations: core/transport (Qt Network, Qt SerialPort, POSIX pty) and
// tests' in-memory pairs. One thread uses a link at a time; every call returns within its wait.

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

class ByteLink {
 public:
  virtual ~ByteLink() = default;

  // What the link is, as the user wrote it: "tcp://127.0.0.1:4000", "serial:/dev/pts/3@115200".
  virtual std::string name() const = 0;

  // Queues `bytes` and pushes them out, waiting at most a few milliseconds for the system to take
  // them (a full socket buffer is the peer's problem, not a hang). Throws LinkClosed.
  virtual void write(std::span<const std::uint8_t> bytes) = 0;

  // The bytes that have arrived, waiting up to `waitMs` [ms] (0: do not wait) for the first of
  // them; empty when none came. Throws LinkClosed once the peer has gone and nothing is left.
  virtual std::vector<std::uint8_t> read(int waitMs) = 0;

  // Closes the link; later calls throw LinkClosed. Closing twice is harmless.
  virtual void close() = 0;
};

}  // namespace trajlab
