// Handing memory freed by a finished phase back to the system.
#pragma once

namespace ttql {

// Returns the heap's free pages to the operating system. Why: glibc keeps memory freed by a
// worker thread in that thread's arena, where the main thread's later allocations cannot use
// it; on a 10^6-state pair each phase (Q* certification, the reference value iteration) frees
// several GB, and without this the next phase's peak adds to theirs. A no-op off glibc.
void release_free_memory();

}  // namespace ttql
