#include "common/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/error.h"

namespace trajlab {

std::string readFile(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error("cannot read " + file + ": read error");
  return text.str();
}

void writeFileAtomically(const std::string& file, const std::string& text) {
  // A unique temporary file beside the target, so that the rename stays on one file system.
  std::string tmp = file + ".tmp-XXXXXX";
  const int fd = mkstemp(tmp.data());
  if (fd < 0) throw Error("cannot write " + file + ": " + std::strerror(errno));

  // Write everything, flush it to disk, then move it into place.
  const char* data = text.data();
  size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw Error("cannot write " + file + ": " + reason);
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  fchmod(fd, 0644);
  const bool synced = ::fsync(fd) == 0;
  const std::string syncError = synced ? "" : std::strerror(errno);
  if (::close(fd) != 0 || !synced) {
    const std::string reason = synced ? std::strerror(errno) : syncError;
    ::unlink(tmp.c_str());
    throw Error("cannot write " + file + ": " + reason);
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error("cannot write " + file + ": " + reason);
  }
}

std::string fileExtension(const std::string& file) {
  const size_t dot = file.find_last_of('.');
  const size_t slash = file.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return file.substr(dot);
}

}  // namespace trajlab
