#pragma once
// The process's allocator policy, set once by each program's main (not by the library: it is a
// process-wide choice).

namespace trajlab {

// Keeps freed memory in the process for reuse. A compare-all (on every GUI edit) allocates and
// frees megabytes of samples; glibc would give them back to the system on each free and fault
// them in again on the next run, which took more than half of the compare-all time.
void keepFreedMemory();

}  // namespace trajlab
