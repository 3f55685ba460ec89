#pragma once
// A stream that passes everything to another (standard output) unchanged and unbuffered, and
// remembers why its first write failed: the standard streams keep only a failbit, so a program
// would end with exit 0 after a full disk or a file size limit (EFBIG, SIGXFSZ being ignored) cut
// its output short.

#include <streambuf>

namespace trajlab {

class CheckedOutput : public std::streambuf {
 public:
  // Writes into `target` (std::cout.rdbuf()), which must outlive this.
  explicit CheckedOutput(std::streambuf* target) : target_(target) {}
  // The errno of the first write that failed (EIO when the target gave none), 0 when none did.
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* text, std::streamsize count) override;
  int sync() override;

 private:
  void fail();
  std::streambuf* target_;
  int error_ = 0;
};

}  // namespace trajlab
