#pragma once
// A relay between a host and the simulated board for fault tests: it opens the board's serial
// device, offers the host a pseudo-terminal of its own, and passes the bytes both ways as they
// come, a chunk (what one read gives, about a frame) at a time: dropped or with one byte
// corrupted at the given probabilities (seeded), or — to make the host vanish mid-run — both
// sides closed once the board has reported Running a number of times (its STATUS, every 100 ms:
// the board sees its port closed, the host its link lost).

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstdint>
#include <random>
#include <string>
#include <thread>

namespace trajlab {

struct RelayFaults {
  double drop = 0;     // a chunk lost [probability]
  double corrupt = 0;  // a chunk with one byte changed [probability]
  unsigned seed = 1;
  int vanishAfter = -1;  // the board's Running STATUS frames before both sides close (−1: never)
};

class PtyRelay {
 public:
  PtyRelay(const std::string& boardDevice, const RelayFaults& faults)
      : faults_(faults), random_(faults.seed) {
    board_ = ::open(boardDevice.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    termios raw{};
    if (board_ >= 0 && ::tcgetattr(board_, &raw) == 0) {
      ::cfmakeraw(&raw);
      ::tcsetattr(board_, TCSANOW, &raw);
    }
    char path[PATH_MAX] = {};
    if (::openpty(&host_, &hostSlave_, path, nullptr, nullptr) == 0) {
      ::tcgetattr(hostSlave_, &raw);
      ::cfmakeraw(&raw);
      ::tcsetattr(hostSlave_, TCSANOW, &raw);
      ::fcntl(host_, F_SETFL, ::fcntl(host_, F_GETFL) | O_NONBLOCK);
    }
    hostDevice_ = path;
    thread_ = std::thread([this] { relay(); });
  }
  ~PtyRelay() {
    stop_ = true;
    thread_.join();
    closeAll();
  }
  PtyRelay(const PtyRelay&) = delete;
  PtyRelay& operator=(const PtyRelay&) = delete;

  // The address the host streams to.
  std::string hostAddress() const { return "serial:" + hostDevice_ + "@500000"; }
  long dropped() const { return dropped_; }
  long corrupted() const { return corrupted_; }
  bool vanished() const { return vanished_; }

 private:
  void closeAll() {
    for (int* fd : {&board_, &host_, &hostSlave_})
      if (*fd >= 0) {
        ::close(*fd);
        *fd = -1;
      }
  }

  // One chunk from `from` to `to`, its faults applied; the board's chunks watched for Running.
  void pass(int from, int to, bool fromHost) {
    std::uint8_t chunk[4096];
    ssize_t got = ::read(from, chunk, sizeof chunk);
    if (got <= 0) return;
    if (!fromHost && faults_.vanishAfter >= 0 &&
        (runningReports_ += running(chunk, got)) >= faults_.vanishAfter) {
      vanished_ = true;
      closeAll();
      return;
    }
    std::uniform_real_distribution<double> chance(0, 1);
    if (chance(random_) < faults_.drop) {
      ++dropped_;
      return;
    }
    if (chance(random_) < faults_.corrupt) {
      chunk[std::uniform_int_distribution<ssize_t>(0, got - 1)(random_)] ^= 0x5A;
      ++corrupted_;
    }
    for (ssize_t done = 0; done < got && !stop_;) {
      const ssize_t put = ::write(to, chunk + done, static_cast<std::size_t>(got - done));
      if (put > 0)
        done += put;
      else
        ::usleep(200);
    }
  }

  // The STATUS frames in the board's bytes that say Running: sync, length 28, type 0x08,
  // sequence (2 bytes), then the state 2.
  int running(const std::uint8_t* chunk, ssize_t got) {
    static constexpr int kStatus[] = {0xA5, 0x5A, 0x1C, 0x00, 0x08, -1, -1, 0x02};
    int found = 0;
    for (ssize_t i = 0; i < got; ++i) {
      const int want = kStatus[matched_];
      if (want < 0 || chunk[i] == want) {
        if (++matched_ == sizeof kStatus / sizeof kStatus[0]) {
          ++found;
          matched_ = 0;
        }
      } else {
        matched_ = chunk[i] == kStatus[0] ? 1 : 0;
      }
    }
    return found;
  }

  void relay() {
    while (!stop_ && !vanished_) {
      pollfd fds[2] = {{host_, POLLIN, 0}, {board_, POLLIN, 0}};
      if (::poll(fds, 2, 20) <= 0) continue;
      if (fds[0].revents & POLLIN) pass(host_, board_, true);
      if (!vanished_ && (fds[1].revents & POLLIN)) pass(board_, host_, false);
    }
  }

  RelayFaults faults_;
  std::mt19937 random_;
  int board_ = -1, host_ = -1, hostSlave_ = -1;
  std::string hostDevice_;
  std::thread thread_;
  std::atomic<bool> stop_{false}, vanished_{false};
  int runningReports_ = 0;   // the board's Running STATUS frames so far
  std::size_t matched_ = 0;  // bytes of such a frame matched so far
  std::atomic<long> dropped_{0}, corrupted_{0};
};

}  // namespace trajlab
