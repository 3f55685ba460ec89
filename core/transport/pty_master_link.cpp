#include "transport/pty_master_link.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "transport/deadline.h"

namespace trajlab {

PtyMasterLink::PtyMasterLink(std::shared_ptr<PseudoTerminal> pty) : pty_(std::move(pty)) {
  pty_->setInUse(true);
}

PtyMasterLink::~PtyMasterLink() {
  close();
}

std::string PtyMasterLink::name() const {
  return "pty " + pty_->slavePath();
}

void PtyMasterLink::throwClosed(const std::string& why) const {
  if (closed_) throw LinkClosed("link " + name() + " is closed");
  throw LinkClosed("link " + name() + " closed: " + why);
}

// Writes what the master takes of the pending bytes now, without waiting.
void PtyMasterLink::pushPending() {
  while (pendingStart_ < pending_.size()) {
    const ssize_t n =
        ::write(pty_->master(), pending_.data() + pendingStart_, pending_.size() - pendingStart_);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    if (n < 0) throwClosed(std::strerror(errno));
    pendingStart_ += static_cast<std::size_t>(n);
  }
  pending_.clear();
  pendingStart_ = 0;
}

// --- Writing: queue, then give the master a few ms to take the queue ---
void PtyMasterLink::write(std::span<const std::uint8_t> bytes) {
  if (closed_) throwClosed("");
  const std::size_t unsent = pending_.size() - pendingStart_;
  requireReadingPeer(unsent + bytes.size(), name());
  pending_.insert(pending_.end(), bytes.begin(), bytes.end());
  // A backlog from before: the slave side is not reading; no wait (the bytes go out during reads).
  const Clock::time_point deadline =
      Clock::now() + std::chrono::milliseconds(unsent > 0 ? 0 : kPtyWriteWaitMs);
  for (;;) {
    pushPending();
    if (pending_.empty()) return;
    pollfd ready{pty_->master(), POLLOUT, 0};
    const int polled = ::poll(&ready, 1, msLeft(deadline));
    if (polled < 0 && errno == EINTR) continue;
    if (polled <= 0) return;
    if (ready.revents & (POLLERR | POLLNVAL)) throwClosed("the master failed");
  }
}

// --- Reading: wait for the first byte (pushing the queue meanwhile), then take all there is ---
std::vector<std::uint8_t> PtyMasterLink::read(int waitMs) {
  if (closed_) throwClosed("");
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(std::max(waitMs, 0));
  std::vector<std::uint8_t> out;
  for (;;) {
    pushPending();
    const short events = POLLIN | (pending_.empty() ? 0 : POLLOUT);
    pollfd ready{pty_->master(), events, 0};
    const int polled = ::poll(&ready, 1, msLeft(deadline));
    if (polled < 0 && errno == EINTR) continue;
    if (polled < 0) throwClosed(std::strerror(errno));
    if (polled == 0) return out;
    if (ready.revents & POLLIN) {
      std::uint8_t chunk[4096];
      while (out.size() < kMaxReadBytes) {
        const ssize_t n =
            ::read(pty_->master(), chunk, std::min(sizeof chunk, kMaxReadBytes - out.size()));
        if (n < 0 && errno == EINTR) continue;
        if (n > 0) {
          out.insert(out.end(), chunk, chunk + n);
          continue;
        }
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
        if (!out.empty()) return out;  // the failure shows on the next read
        throwClosed(n == 0 ? "end of file" : std::strerror(errno));
      }
      if (!out.empty()) return out;
    } else if (ready.revents & (POLLHUP | POLLERR | POLLNVAL)) {
      throwClosed("the master hung up");
    }
    if (msLeft(deadline) == 0) return out;
  }
}

void PtyMasterLink::close() {
  if (closed_) return;
  closed_ = true;
  pending_.clear();
  pendingStart_ = 0;
  pty_->setInUse(false);
}

}  // namespace trajlab
