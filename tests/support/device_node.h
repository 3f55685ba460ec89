#pragma once
// A character device in a test's own folder standing for /dev/null or /dev/full, so that a writer
// that renames over its target (or follows a symbolic link and renames over what it names, as
// QSaveFile does) replaces that node, never the machine's device: made with mknod where the test
// may (root), else a symbolic link to the device (a user who may not make a device cannot replace
// one in /dev either).

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <string>

namespace trajlab {

// The memory devices' numbers (major 1, Documentation/admin-guide/devices.txt).
enum class MemoryDevice : unsigned { Null = 3, Full = 7 };

// Makes `file` a character device that is `device`; false when neither way works.
inline bool makeDeviceNode(const std::string& file, MemoryDevice device) {
  if (::mknod(file.c_str(), S_IFCHR | 0666, makedev(1, static_cast<unsigned>(device))) == 0)
    return true;
  const char* target = device == MemoryDevice::Null ? "/dev/null" : "/dev/full";
  return ::symlink(target, file.c_str()) == 0;
}

// Whether `file` still is a character device (through a symbolic link, if it is one).
inline bool isCharacterDevice(const std::string& file) {
  struct stat info {};
  return ::stat(file.c_str(), &info) == 0 && S_ISCHR(info.st_mode);
}

}  // namespace trajlab
