#include "common/live_temporaries.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>

#include "common/error.h"

namespace trajlab {

namespace {

// A slot is free, being filled by LiveTemporary, or live (the handler removes its path).
enum SlotState : int { kFree, kFilling, kLive };
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the states");

struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};

Slot slots[kMaxLiveTemporaries];

// The signals whose default action ends the program (with or without a core dump) and that can be
// caught, but the real-time ones and SIGXFSZ (ignored instead).
constexpr int kEndingSignals[] = {SIGHUP,    SIGINT,  SIGQUIT,   SIGILL,  SIGTRAP, SIGABRT, SIGBUS,
                                  SIGFPE,    SIGUSR1, SIGSEGV,   SIGUSR2, SIGPIPE, SIGALRM, SIGTERM,
                                  SIGSTKFLT, SIGXCPU, SIGVTALRM, SIGPROF, SIGIO,   SIGPWR,  SIGSYS};

// Installs `action` for `signal` only where the program left the default action.
void replaceDefault(int signal, const struct sigaction& action) {
  struct sigaction previous {};
  const bool defaultAction = ::sigaction(signal, nullptr, &previous) == 0 &&
                             !(previous.sa_flags & SA_SIGINFO) && previous.sa_handler == SIG_DFL;
  if (defaultAction) ::sigaction(signal, &action, nullptr);
}

// Async-signal-safe: atomic loads, unlink and raise only.
void removeLiveTemporaries(int signal) {
  for (Slot& slot : slots)
    if (slot.state.load(std::memory_order_acquire) == kLive) ::unlink(slot.path);
  // SA_RESETHAND has restored the default action; the signal, blocked while the handler runs, is
  // delivered again when it returns and ends the program as it would have.
  ::raise(signal);
}

}  // namespace

LiveTemporary::LiveTemporary(const std::string& path, const std::string& file) {
  std::error_code ec;
  const std::string absolute = std::filesystem::absolute(path, ec).string();
  if (ec || absolute.size() >= PATH_MAX)
    throw WriteError("cannot write " + file + ": " + std::strerror(ec ? ec.value() : ENAMETOOLONG));
  for (int i = 0; i < kMaxLiveTemporaries; ++i) {
    int expected = kFree;
    if (!slots[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acquire))
      continue;
    std::memcpy(slots[i].path, absolute.c_str(), absolute.size() + 1);
    slots[i].state.store(kLive, std::memory_order_release);
    slot_ = i;
    return;
  }
  throw WriteError("cannot write " + file + ": more than " + std::to_string(kMaxLiveTemporaries) +
                   " files are being written at once");
}

void LiveTemporary::forget() {
  if (slot_ < 0) return;
  slots[slot_].state.store(kFree, std::memory_order_release);
  slot_ = -1;
}

void guardFileWrites() {
  // A file size limit: write() fails with EFBIG and the writer says so.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  replaceDefault(SIGXFSZ, ignore);
  // The ending signals: the temporaries removed, then the default action. Every signal is blocked
  // while the handler runs, so that a second one cannot end the program halfway through.
  struct sigaction action {};
  action.sa_handler = removeLiveTemporaries;
  action.sa_flags = SA_RESETHAND;
  sigfillset(&action.sa_mask);
  for (int signal : kEndingSignals) replaceDefault(signal, action);
  for (int signal = SIGRTMIN; signal <= SIGRTMAX; ++signal) replaceDefault(signal, action);
}

}  // namespace trajlab
