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
  // Records `path` (made absolute, so that a later change of folder does not matter). Throws Error
  // "cannot write FILE: more than 32 files are being written at once" when the table is full.
  LiveTemporary(const std::string& path, const std::string& file);
  ~LiveTemporary() { forget(); }
  LiveTemporary(const LiveTemporary&) = delete;
  LiveTemporary& operator=(const LiveTemporary&) = delete;

  // The file is gone (renamed into place or removed): a signal no longer removes anything.
  void forget();

 private:
  int slot_ = -1;
};

// Installs a handler for SIGINT, SIGTERM and SIGHUP (each only where the program left the default
// action) that removes every live temporary file, then lets the signal end the program as it would
// have without the handler. Process-wide, so each program's main calls it once.
void removeTemporariesOnSignal();

}  // namespace trajlab
