#pragma once
// The process's allocator policy, set once by each program's main (not by the library: it is a
// process-wide choice), and the call that gives the memory it keeps back to the system.

namespace trajlab {

// Keeps freed memory in the process for reuse. A compare-all (on every GUI edit) allocates and
// frees megabytes of samples; glibc would give them back to the system on each free and fault
// them in again on the next run, which took more than half of the compare-all time.
// Every thread allocates from the one (main) arena: with this trim threshold glibc never shrinks
// a thread arena, not even in malloc_trim, so each kept its high-water mark resident (the window's
// long run, 1 000 edits: with 8 arenas a core, 11 arenas of 13-25 MiB each and the anonymous
// memory 82 % above the start; with two arenas, 30 % above it; malloc's blocks in use 1.4-4 %
// above it both times). One arena left compare-all, sweep and simulate-all within the
// benchmarks' run-to-run noise on two cores.
void keepFreedMemory();

// Gives the free memory the policy above keeps back to the system (malloc_trim): for a program
// that has gone idle. Costs the next burst of work its page faults, nothing else.
void giveBackFreedMemory();

}  // namespace trajlab
