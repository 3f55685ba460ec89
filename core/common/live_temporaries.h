#pragma once
// The temporary files being written right now (AtomicFileWriter's), so that a program interrupted
// by a signal removes them: a fixed table of paths that a signal handler reads without allocating
// or locking.

#include <string>

namespace trajlab {

// At most this many temporary files are written at once.
constexpr int kMaxLiveTemporaries = 32;

// One live temporary file, from construction to destruction (or forget()).
class LiveTemporary {
 public:
  // Records `path` (made absolute, so that a later change of folder does not matter). Throws
  // WriteError "cannot write FILE: more than 32 files are being written at once" when the table
  // is full.
  LiveTemporary(const std::string& path, const std::string& file);
  ~LiveTemporary() { forget(); }
  LiveTemporary(const LiveTemporary&) = delete;
  LiveTemporary& operator=(const LiveTemporary&) = delete;

  // The file is gone (renamed into place or removed): a signal no longer removes anything.
  void forget();

 private:
  int slot_ = -1;
};

// What every program that writes files does with its signals, process-wide, so each program's main
// calls it once, first:
// - SIGXFSZ is ignored: a file size limit (ulimit -f, RLIMIT_FSIZE) then makes write() fail with
//   EFBIG, which the writer reports as it reports a full disk, instead of ending the program
//   without a word and leaving its temporary behind.
// - Every other signal whose default action ends the program and that can be caught (SIGHUP,
//   SIGINT, SIGQUIT, SIGILL, SIGTRAP, SIGABRT, SIGBUS, SIGFPE, SIGUSR1, SIGSEGV, SIGUSR2, SIGPIPE,
//   SIGALRM, SIGTERM, SIGSTKFLT, SIGXCPU, SIGVTALRM, SIGPROF, SIGIO, SIGPWR, SIGSYS and the
//   real-time signals) removes every live temporary file, then ends the program as it would have
//   without the handler (the same signal, a core dump where that is its default). Each only where
//   the program left the default action (a sanitizer's or a debugger's handler is kept).
void guardFileWrites();

}  // namespace trajlab
