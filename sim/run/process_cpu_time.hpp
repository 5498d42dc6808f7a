// CPU seconds used so far by every thread of the process: the benchmarks' per-CPU-second rates
// and the renderer's phase times, which on a shared machine mean more than wall-clock times.
#pragma once

#include <ctime>

namespace blast {

inline double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace blast
