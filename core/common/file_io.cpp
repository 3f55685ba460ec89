#include "common/file_io.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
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

std::string writeFailureReason(int error) {
  std::string why = std::strerror(error);
  struct rlimit limit {};
  if (error == EFBIG && ::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    why += " (the file size limit, ulimit -f, is " + std::to_string(limit.rlim_cur) + " bytes)";
  return why;
}

namespace {

// "cannot write FILE: reason".
WriteError writeFailure(const std::string& file, int error) {
  return WriteError("cannot write " + file + ": " + writeFailureReason(error));
}

}  // namespace

// A buffered stream onto a file descriptor that remembers the first write error and throws it.
class AtomicFileWriter::Buffer : public std::streambuf {
 public:
  Buffer(int fd, std::string file) : fd_(fd), file_(std::move(file)), data_(1 << 16) {
    setp(data_.data(), data_.data() + data_.size());
  }
  int fd() const { return fd_; }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    flushBuffer();
    if (!traits_type::eq_int_type(c, traits_type::eof())) sputc(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  int sync() override {
    flushBuffer();
    return 0;
  }

 private:
  // Writes out the buffer; throws WriteError on the first failure (the stream passes it on).
  void flushBuffer() {
    const char* data = pbase();
    size_t left = static_cast<size_t>(pptr() - pbase());
    setp(data_.data(), data_.data() + data_.size());
    if (error_ != 0) throw writeFailure(file_, error_);
    while (left > 0) {
      const ssize_t n = ::write(fd_, data, left);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        error_ = errno;
        throw writeFailure(file_, error_);
      }
      data += n;
      left -= static_cast<size_t>(n);
    }
  }
  int fd_;
  std::string file_;
  int error_ = 0;
  std::vector<char> data_;
};

namespace {

// Bytes of the file name kept in the temporary's name: short enough that a name of up to NAME_MAX
// (255) bytes still has a temporary name, long enough to tell whose temporary it is.
constexpr size_t kTemporaryPrefixBytes = 16;
constexpr int kTemporaryAttempts = 100;

// "dir/.<at most 16 bytes of the name, cut at a UTF-8 character boundary>.tmp-" for dir/name.
std::string temporaryStem(const std::string& file) {
  const size_t slash = file.find_last_of('/');
  const size_t nameStart = slash == std::string::npos ? 0 : slash + 1;
  size_t cut = std::min(file.size(), nameStart + kTemporaryPrefixBytes);
  while (cut > nameStart && cut < file.size() &&
         (static_cast<unsigned char>(file[cut]) & 0xC0) == 0x80)
    --cut;
  return file.substr(0, nameStart) + "." + file.substr(nameStart, cut - nameStart) + ".tmp-";
}

// Six random letters and digits.
std::string randomSuffix() {
  static constexpr char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  thread_local std::mt19937_64 random{std::random_device{}()};
  std::uniform_int_distribution<size_t> pick(0, sizeof kChars - 2);
  std::string suffix(6, ' ');
  for (char& c : suffix) c = kChars[pick(random)];
  return suffix;
}

// What a writer of `file` does: replace `path` (`file`, or the regular file a symbolic link names)
// through a temporary, or write through `file` (a FIFO or a character device). Refuses anything
// else with WriteError.
struct Target {
  std::string path;
  bool through = false;
  bool fifo = false;
};

// The kind of a file that is neither regular, a FIFO nor a character device, for messages.
const char* otherKind(mode_t mode) {
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

Target targetOf(const std::string& file) {
  struct stat info {};
  // None yet (or unreachable: creating the temporary says why).
  if (::stat(file.c_str(), &info) != 0) return {file};
  if (S_ISREG(info.st_mode)) {
    // A symbolic link stays one: the file it names is replaced.
    struct stat link {};
    char* resolved = ::lstat(file.c_str(), &link) == 0 && S_ISLNK(link.st_mode)
                         ? ::realpath(file.c_str(), nullptr)
                         : nullptr;
    Target target{resolved ? std::string(resolved) : file};
    std::free(resolved);
    return target;
  }
  if (S_ISFIFO(info.st_mode) || S_ISCHR(info.st_mode)) return {file, true, S_ISFIFO(info.st_mode)};
  if (S_ISDIR(info.st_mode)) throw WriteError("cannot write " + file + ": it is a folder");
  throw WriteError("cannot write " + file + ": it is " + otherKind(info.st_mode) +
                   "; TrajLab replaces regular files and writes through FIFOs and character "
                   "devices (such as /dev/null) only");
}

// Opens a FIFO or a character device for writing through, without waiting: a FIFO no program
// reads is refused, a device that is not ready (a serial line without carrier) is not waited for.
// Writes then wait as they would on any file.
int openThrough(const std::string& file, bool fifo) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0 && errno == ENXIO && fifo)
    throw WriteError("cannot write " + file +
                     ": it is a FIFO no program is reading (start the reader first)");
  if (fd < 0) throw writeFailure(file, errno);
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    const int error = errno;
    ::close(fd);
    throw writeFailure(file, error);
  }
  return fd;
}

// Creates a new temporary file beside `path` (the rename stays on one file system) with the mode
// any program gives a new file (0666 & ~umask, applied by open) and returns its descriptor.
int createTemporary(const std::string& path, const std::string& file, std::string& temporary) {
  const std::string stem = temporaryStem(path);
  int error = EEXIST;
  for (int attempt = 0; attempt < kTemporaryAttempts && error == EEXIST; ++attempt) {
    temporary = stem + randomSuffix();
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    error = errno;
  }
  throw writeFailure(file, error);
}

// An existing file keeps its permission bits (rwx for user, group and others) when replaced.
void keepPermissions(const std::string& path, const std::string& file, int fd) {
  struct stat existing {};
  if (::stat(path.c_str(), &existing) != 0 || !S_ISREG(existing.st_mode)) return;
  if (::fchmod(fd, existing.st_mode & 0777) != 0) throw writeFailure(file, errno);
}

// "2.25 GB", "512 kB", "12 bytes" (decimal units, 3 significant digits).
std::string byteCount(double bytes) {
  static constexpr const char* kUnits[] = {"kB", "MB", "GB", "TB", "PB", "EB"};
  if (bytes < 1e3) return fmt(bytes) + " bytes";
  int unit = 0;
  for (bytes /= 1e3; bytes >= 1e3 && unit + 1 < static_cast<int>(std::size(kUnits)); ++unit)
    bytes /= 1e3;
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %s", bytes, kUnits[unit]);
  return text;
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(const std::string& file) : file_(file) {
  const Target target = targetOf(file);
  through_ = target.through;
  int fd = -1;
  if (through_) {
    fd = openThrough(file, target.fifo);
  } else {
    target_ = target.path;
    fd = createTemporary(target_, file, temporary_);
    try {
      live_.emplace(temporary_, file);
      keepPermissions(target_, file, fd);
    } catch (...) {
      ::close(fd);
      ::unlink(temporary_.c_str());
      throw;
    }
  }
  buffer_ = std::make_unique<Buffer>(fd, file);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
  stream_->exceptions(std::ios::badbit);  // the buffer's WriteError reaches the writer's caller
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  ::close(buffer_->fd());
  if (!through_) ::unlink(temporary_.c_str());
}

std::ostream& AtomicFileWriter::stream() {
  return *stream_;
}

void AtomicFileWriter::requireSpace(double bytes, const std::string& what) const {
  if (through_) return;
  struct statvfs fileSystem {};
  if (::fstatvfs(buffer_->fd(), &fileSystem) != 0) return;  // unknown: write() still reports ENOSPC
  const double free =
      static_cast<double>(fileSystem.f_bavail) * static_cast<double>(fileSystem.f_frsize);
  if (bytes > free)
    throw WriteError("cannot write " + file_ + ": " + what + " need up to " + byteCount(bytes) +
                     ", more than the " + byteCount(free) + " free on its file system");
}

void AtomicFileWriter::commit() {
  // Everything written (a failure throws here), on disk, then moved into place; any failure keeps
  // the old file. A FIFO or a device has nothing to sync or rename.
  stream_->flush();
  int error = buffer_->error();
  if (error == 0 && !through_ && ::fsync(buffer_->fd()) != 0) error = errno;
  if (::close(buffer_->fd()) != 0 && error == 0) error = errno;
  if (error == 0 && !through_ && std::rename(temporary_.c_str(), target_.c_str()) != 0)
    error = errno;
  committed_ = true;
  if (error != 0 && !through_) ::unlink(temporary_.c_str());
  live_.reset();  // after the rename or the removal: until then a signal removes the temporary
  if (error != 0) throw writeFailure(file_, error);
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
