#pragma once
// The process's allocator policy, set once by each program's main (not by the library: it is a
// process-wide choice).

namespace trajlab {

// Keeps freed memory in the process for reuse. A compare-all (on every GUI edit) allocates and
// frees megabytes of samples; glibc would give them back to the system on each free and fault
// them in again on the next run, which took more than half of the compare-all time.
// The background threads (planning, simulation) share at most two arenas: glibc makes up to 8 per
// core, one after another as threads come and go, and each keeps what its fragmentation leaves
// resident (the window's long run: after 1 000 edits 11 arenas held 13-25 MiB each, the
// anonymous memory 82 % above the start with malloc's blocks in use 1.4 % above it).
void keepFreedMemory();

}  // namespace trajlab
