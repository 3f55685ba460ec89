#pragma once
// A pseudo-terminal pair for the controller side: the master is the controller's end, the slave
// path (/dev/pts/N) is what a host opens as a serial port. Both ends stay open as long as the
// pair lives, so that the master never sees EIO while no host has the slave open.

#include <memory>
#include <string>

namespace trajlab {

class PseudoTerminal {
 public:
  // Opens a pair (openpty), makes the slave raw (cfmakeraw) and the master non-blocking. Throws
  // Error "cannot open a pseudo-terminal: No such file or directory".
  static std::shared_ptr<PseudoTerminal> open();

  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
  ~PseudoTerminal();

  // The master's file descriptor (non-blocking, close-on-exec).
  int master() const { return master_; }

  // The slave's path: "/dev/pts/7".
  const std::string& slavePath() const { return slavePath_; }

  // Whether a link over the master is open (one at a time): set by the link, read by the listener.
  bool inUse() const { return inUse_; }
  void setInUse(bool inUse) { inUse_ = inUse; }

 private:
  PseudoTerminal(int master, int slave, std::string slavePath);

  int master_;             // the controller's end
  int slave_;              // held open, never read
  std::string slavePath_;  // what a host opens
  bool inUse_ = false;     // a link over the master is open
};

}  // namespace trajlab
