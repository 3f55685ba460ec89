#pragma once
// This process's resident memory, after glibc has given its free pages back (malloc_trim), so
// that what is compared is what is in use, not what the allocator happens to hold; and the part
// of it that is malloc's blocks in use (to tell a growing heap from growth elsewhere).

#include <malloc.h>
#include <unistd.h>

#include <fstream>

namespace trajlab {

// Resident memory now [MiB] (/proc/self/statm), after malloc_trim(0).
inline double residentMiB() {
  malloc_trim(0);
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

// Bytes in malloc's blocks in use now, over every arena and mmapped block [MiB].
inline double heapInUseMiB() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd) / (1 << 20);
}

}  // namespace trajlab
