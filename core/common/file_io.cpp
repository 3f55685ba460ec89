#include "common/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <streambuf>
#include <vector>

#include "common/error.h"
#include "common/limits.h"
#include "common/message_text.h"

namespace trajlab {

std::string readFile(const std::string& file) {
  // Opened without blocking (a FIFO or a device would wait or never end), then only a regular
  // file of bounded size is read.
  const auto fail = [&](const std::string& why) {
    return Error("cannot read " + printable(file, 200) + ": " + why);
  };
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw fail(std::strerror(errno));
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    const int error = errno;
    ::close(fd);
    throw fail(std::strerror(error));
  }
  if (!S_ISREG(info.st_mode)) {
    ::close(fd);
    throw fail(S_ISDIR(info.st_mode) ? "it is a folder" : "it is not a regular file");
  }
  if (static_cast<unsigned long long>(info.st_size) > limits::kMaxInputFileBytes) {
    ::close(fd);
    throw fail("it has " + std::to_string(info.st_size) + " bytes, more than the " +
               std::to_string(limits::kMaxInputFileBytes) + " TrajLab reads");
  }
  // Read to the end, but never past the limit (the file may grow while it is read).
  std::string text;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw fail(std::strerror(error));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<size_t>(n));
    if (text.size() > limits::kMaxInputFileBytes) {
      ::close(fd);
      throw fail("it has more than the " + std::to_string(limits::kMaxInputFileBytes) +
                 " bytes TrajLab reads");
    }
  }
  ::close(fd);
  return text;
}

// A buffered stream onto a file descriptor that remembers the first write error.
class AtomicFileWriter::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd), data_(1 << 16) {
    setp(data_.data(), data_.data() + data_.size());
  }
  int fd() const { return fd_; }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!flushBuffer()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) sputc(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  int sync() override { return flushBuffer() ? 0 : -1; }

 private:
  bool flushBuffer() {
    const char* data = pbase();
    size_t left = static_cast<size_t>(pptr() - pbase());
    while (left > 0 && error_ == 0) {
      const ssize_t n = ::write(fd_, data, left);
      if (n < 0) {
        if (errno != EINTR) error_ = errno;
        continue;
      }
      data += n;
      left -= static_cast<size_t>(n);
    }
    setp(data_.data(), data_.data() + data_.size());
    return error_ == 0;
  }
  int fd_;
  int error_ = 0;
  std::vector<char> data_;
};

AtomicFileWriter::AtomicFileWriter(const std::string& file) : file_(file) {
  // A unique temporary file beside the target, so that the rename stays on one file system.
  temporary_ = file + ".tmp-XXXXXX";
  const int fd = mkstemp(temporary_.data());
  if (fd < 0) throw Error("cannot write " + file + ": " + std::strerror(errno));
  fchmod(fd, 0644);
  buffer_ = std::make_unique<Buffer>(fd);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  ::close(buffer_->fd());
  ::unlink(temporary_.c_str());
}

std::ostream& AtomicFileWriter::stream() {
  return *stream_;
}

void AtomicFileWriter::commit() {
  // Everything written, on disk, then moved into place; any failure keeps the old file.
  stream_->flush();
  int error = buffer_->error();
  if (error == 0 && ::fsync(buffer_->fd()) != 0) error = errno;
  if (::close(buffer_->fd()) != 0 && error == 0) error = errno;
  if (error == 0 && std::rename(temporary_.c_str(), file_.c_str()) != 0) error = errno;
  committed_ = true;
  if (error != 0) {
    ::unlink(temporary_.c_str());
    throw Error("cannot write " + file_ + ": " + std::strerror(error));
  }
}

void writeFileAtomically(const std::string& file, const std::string& text) {
  AtomicFileWriter writer(file);
  writer.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  writer.commit();
}

std::string fileExtension(const std::string& file) {
  const size_t dot = file.find_last_of('.');
  const size_t slash = file.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return file.substr(dot);
}

}  // namespace trajlab
