#pragma once
// Whole-file reads and atomic writes: a failed write never leaves a half-written file behind.

#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "common/live_temporaries.h"

namespace trajlab {

// Reads a whole regular file of at most limits::kMaxInputFileBytes, without ever blocking (FIFOs,
// devices and folders are refused). Throws Error "cannot read FILE: reason".
std::string readFile(const std::string& file);

// A file written through a temporary file in the same folder, moved over `file` only by commit():
// until then (and when anything fails) the old file is untouched. For files written piece by piece,
// such as a streamed trajectory. The temporary is named ".<the first 16 bytes of the name>.tmp-"
// and six random letters or digits, so that any legal name has one; it is removed when the writer
// is destroyed uncommitted, and by a SIGINT, SIGTERM or SIGHUP once the program's main has called
// removeTemporariesOnSignal(). The file written has the permission bits of the file it replaces,
// or those any program gives a new file (0666 & ~umask).
class AtomicFileWriter {
 public:
  // Creates the temporary file. Throws Error "cannot write FILE: reason".
  explicit AtomicFileWriter(const std::string& file);
  ~AtomicFileWriter();  // removes the temporary file unless committed
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  std::ostream& stream();
  // Refuses to write what may not fit: throws Error "cannot write FILE: WHAT need up to 2.25 GB,
  // more than the 1.03 GB free on its file system" when `bytes` exceeds the space left to
  // unprivileged users on the temporary's file system.
  void requireSpace(double bytes, const std::string& what) const;
  // Flushes, syncs to disk and renames into place. Throws Error "cannot write FILE: reason".
  void commit();

 private:
  class Buffer;
  std::string file_, temporary_;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  std::optional<LiveTemporary> live_;  // the temporary, for the signal handler
  bool committed_ = false;
};

// Writes `text` to `file` atomically (an AtomicFileWriter, committed).
void writeFileAtomically(const std::string& file, const std::string& text);

// The extension of a file name with its dot (".json"), or "" when there is none.
std::string fileExtension(const std::string& file);

}  // namespace trajlab
