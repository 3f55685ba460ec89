#pragma once
// A serial device (the simulated board's pseudo-terminal) opened raw by a test: bytes written,
// bytes read until a condition or a deadline, closed to end the board's input.

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace trajlab {

class RawPort {
 public:
  explicit RawPort(const std::string& device)
      : fd_(::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC)) {
    termios settings{};
    if (fd_ >= 0 && ::tcgetattr(fd_, &settings) == 0) {
      ::cfmakeraw(&settings);
      ::tcsetattr(fd_, TCSANOW, &settings);
    }
  }
  ~RawPort() { close(); }
  RawPort(const RawPort&) = delete;
  RawPort& operator=(const RawPort&) = delete;

  bool isOpen() const { return fd_ >= 0; }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

  // Writes all of `bytes` (waiting while the pty is full).
  void write(std::span<const std::uint8_t> bytes) {
    for (std::size_t done = 0; done < bytes.size() && fd_ >= 0;) {
      const ssize_t put = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (put > 0) {
        done += static_cast<std::size_t>(put);
      } else {
        pollfd wait{fd_, POLLOUT, 0};
        ::poll(&wait, 1, 10);
      }
    }
  }
  void write(const std::string& text) {
    write({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
  }

  // Reads into `received` until `done(received)` or `ms` [ms] have passed; whether `done` held.
  bool readUntil(const std::function<bool(const std::vector<std::uint8_t>&)>& done, int ms) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (!done(received)) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0 || fd_ < 0) return false;
      pollfd wait{fd_, POLLIN, 0};
      if (::poll(&wait, 1, static_cast<int>(std::min<long>(left.count(), 50))) <= 0) continue;
      std::uint8_t chunk[4096];
      const ssize_t got = ::read(fd_, chunk, sizeof chunk);
      if (got > 0) received.insert(received.end(), chunk, chunk + got);
    }
    return true;
  }

  std::vector<std::uint8_t> received;  // everything read so far

 private:
  int fd_;
};

}  // namespace trajlab
