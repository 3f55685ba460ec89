#include "common/memory_policy.h"

#include <cstdlib>  // defines __GLIBC__ on glibc systems

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace trajlab {

void keepFreedMemory() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 64 << 20);   // blocks up to 64 MiB from the heap [bytes]
  mallopt(M_TRIM_THRESHOLD, 512 << 20);  // free heap kept up to 512 MiB [bytes]
  mallopt(M_ARENA_MAX, 1);               // every thread allocates from the main arena
#endif
}

void giveBackFreedMemory() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

}  // namespace trajlab
