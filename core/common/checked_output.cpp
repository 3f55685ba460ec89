#include "common/checked_output.h"

#include <cerrno>

namespace trajlab {

CheckedOutput::int_type CheckedOutput::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  errno = 0;
  if (traits_type::eq_int_type(target_->sputc(traits_type::to_char_type(c)), traits_type::eof())) {
    fail();
    return traits_type::eof();
  }
  return c;
}

std::streamsize CheckedOutput::xsputn(const char* text, std::streamsize count) {
  errno = 0;
  const std::streamsize written = target_->sputn(text, count);
  if (written != count) fail();
  return written;
}

int CheckedOutput::sync() {
  errno = 0;
  if (target_->pubsync() == 0) return 0;
  fail();
  return -1;
}

// Right after the failed call, errno is the reason the target's write(2) gave.
void CheckedOutput::fail() {
  if (error_ == 0) error_ = errno != 0 ? errno : EIO;
}

}  // namespace trajlab
