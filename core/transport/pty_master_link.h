#pragma once
// A ByteLink over a pseudo-terminal's master (POSIX read, write and poll; non-blocking): the
// controller's end when a host opens the slave path as a serial port. The pair outlives the link,
// so a listener can hand out a new link over the same master after this one is closed.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "link/byte_link.h"
#include "transport/pseudo_terminal.h"

namespace trajlab {

// The longest a write waits for the master to take its bytes [ms]; what it has not taken stays
// queued and goes out during later reads and writes.
inline constexpr int kPtyWriteWaitMs = 20;

class PtyMasterLink : public ByteLink {
 public:
  // A link over `pty`'s master, which it marks in use until the link is closed or destroyed.
  explicit PtyMasterLink(std::shared_ptr<PseudoTerminal> pty);
  ~PtyMasterLink() override;

  // "pty /dev/pts/7".
  std::string name() const override;

  // Throws LinkClosed "link pty /dev/pts/7 closed: Input/output error" when the master fails.
  void write(std::span<const std::uint8_t> bytes) override;

  // The bytes the host wrote to the slave, waiting up to `waitMs` [ms] for the first. While the
  // pair lives the master never sees the host leave: a host that closes the slave just goes quiet.
  std::vector<std::uint8_t> read(int waitMs) override;

  void close() override;

 private:
  [[noreturn]] void throwClosed(const std::string& why) const;
  void pushPending();

  std::shared_ptr<PseudoTerminal> pty_;
  std::vector<std::uint8_t> pending_;  // bytes the master has not taken yet
  std::size_t pendingStart_ = 0;       // the first of them in `pending_`
  bool closed_ = false;                // `close` was called
};

}  // namespace trajlab
