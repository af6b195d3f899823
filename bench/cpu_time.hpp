// CPU time of this process, for the benchmarks: the machine is shared by several jobs, so
// wall-clock times vary far more than CPU times.
#pragma once
#include <time.h>

namespace ttql::timing {

inline double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace ttql::timing
