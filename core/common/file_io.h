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
// is destroyed uncommitted, and by any signal that ends the program once its main has called
// guardFileWrites(). The file written has the permission bits of the file it replaces, or those
// any program gives a new file (0666 & ~umask).
//
// What `file` is decides how it is written; nothing but a regular file is ever replaced:
// - missing, or a regular file: replaced whole as above; a symbolic link to a regular file keeps
//   pointing at it (its target is the file replaced);
// - a FIFO or a character device (a pipe, a terminal, /dev/null, /dev/stdout): written through,
//   as a shell's `>` does, with no temporary and no rename: what is written cannot be withdrawn
//   (writesThrough()). A FIFO no program reads yet is refused rather than waited for;
// - anything else (a folder, a block device, a socket) is refused, naming what it is.
// Every failure throws WriteError "cannot write FILE: reason", FILE as given; the first failed
// write throws at once (from the stream), so that a full disk or a file size limit (EFBIG, with
// guardFileWrites' SIGXFSZ ignored; the limit is named) stops the work writing into it.
class AtomicFileWriter {
 public:
  // Creates the temporary file (or opens the FIFO or device). Throws WriteError.
  explicit AtomicFileWriter(const std::string& file);
  ~AtomicFileWriter();  // removes the temporary file unless committed
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  // Where to write; a failed write throws WriteError.
  std::ostream& stream();
  // Whether `file` is written through (a FIFO or a character device): rows written are final, as
  // on standard output, so what can be refused must be refused before the first.
  bool writesThrough() const { return through_; }
  // Refuses to write what may not fit: throws WriteError "cannot write FILE: WHAT need up to
  // 2.25 GB, more than the 1.03 GB free on its file system" when `bytes` exceeds the space left
  // to unprivileged users on the temporary's file system. Nothing to check when written through.
  void requireSpace(double bytes, const std::string& what) const;
  // Flushes, syncs to disk and renames into place (written through: flushes and closes). Throws
  // WriteError.
  void commit();

 private:
  class Buffer;
  std::string file_;       // as given, for messages
  std::string target_;     // the regular file replaced (a symbolic link's target)
  std::string temporary_;  // beside target_; empty when written through
  bool through_ = false;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  std::optional<LiveTemporary> live_;  // the temporary, for the signal handler
  bool committed_ = false;
};

// Why a write failed, for "cannot write X: …": strerror(error), and for EFBIG the file size limit
// that caused it ("File too large (the file size limit, ulimit -f, is 1024 bytes)").
std::string writeFailureReason(int error);

// Writes `text` to `file` atomically (an AtomicFileWriter, committed).
void writeFileAtomically(const std::string& file, const std::string& text);

// The extension of a file name with its dot (".json"), or "" when there is none.
std::string fileExtension(const std::string& file);

}  // namespace trajlab
