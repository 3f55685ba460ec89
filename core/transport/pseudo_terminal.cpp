#include "transport/pseudo_terminal.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>

#include "common/error.h"

namespace trajlab {

namespace {

[[noreturn]] void fail(int code) {
  throw Error(std::string("cannot open a pseudo-terminal: ") + std::strerror(code));
}

}  // namespace

std::shared_ptr<PseudoTerminal> PseudoTerminal::open() {
  int master = -1, slave = -1;
  if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) fail(errno);
  // From here on the pair closes itself on failure.
  char path[PATH_MAX];
  const int named = ttyname_r(slave, path, sizeof path);
  std::shared_ptr<PseudoTerminal> pty(
      new PseudoTerminal(master, slave, named == 0 ? std::string(path) : std::string()));
  if (named != 0) fail(named);
  termios settings{};
  if (tcgetattr(slave, &settings) != 0) fail(errno);
  cfmakeraw(&settings);
  if (tcsetattr(slave, TCSANOW, &settings) != 0) fail(errno);
  const int flags = fcntl(master, F_GETFL);
  if (flags < 0 || fcntl(master, F_SETFL, flags | O_NONBLOCK) != 0) fail(errno);
  if (fcntl(master, F_SETFD, FD_CLOEXEC) != 0 || fcntl(slave, F_SETFD, FD_CLOEXEC) != 0)
    fail(errno);
  return pty;
}

PseudoTerminal::PseudoTerminal(int master, int slave, std::string slavePath)
    : master_(master), slave_(slave), slavePath_(std::move(slavePath)) {}

PseudoTerminal::~PseudoTerminal() {
  ::close(master_);
  ::close(slave_);
}

}  // namespace trajlab
