#pragma once
// This process's memory as the kernel and malloc see it now: the anonymous resident memory (what
// the process allocated: heap, stacks, the GL driver's buffers and compiled code), the file-backed
// resident memory (the program's and the libraries' pages read from disk, which grow as more of
// their code runs and which the kernel may drop at any time), and the parts of the anonymous
// memory that are malloc's blocks in use and its main heap. To compare what is in use rather than
// what the allocator keeps for reuse, give that back first (giveBackFreedMemory).

#include <malloc.h>

#include <fstream>
#include <string>

namespace trajlab {

// The field `name` of /proc/self/status ("RssAnon") [MiB]; −1 when it has none.
inline double statusMiB(const std::string& name) {
  std::ifstream status("/proc/self/status");
  std::string key;
  long kib = 0;
  while (status >> key) {
    if (key == name + ":") {
      status >> kib;
      return static_cast<double>(kib) / 1024;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

// Anonymous resident memory now [MiB].
inline double anonymousMiB() {
  return statusMiB("RssAnon");
}
// File-backed resident memory now [MiB].
inline double fileBackedMiB() {
  return statusMiB("RssFile");
}

// Of the anonymous resident memory, the main heap's mapping ([heap] in /proc/self/smaps) [MiB]:
// malloc's main arena, its blocks in use and what it keeps around them; big blocks malloc maps on
// their own and the GL driver's mappings are outside it.
inline double mainHeapMiB() {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool heap = false;
  while (std::getline(smaps, line)) {
    if (line.size() > 6 && line.compare(line.size() - 6, 6, "[heap]") == 0)
      heap = true;
    else if (heap && line.rfind("Rss:", 0) == 0)
      return static_cast<double>(std::stol(line.substr(4))) / 1024;
  }
  return 0;
}

// Bytes in malloc's blocks in use now, over every arena and mmapped block [MiB].
inline double heapInUseMiB() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd) / (1 << 20);
}

}  // namespace trajlab
