// CPU seconds used so far by every thread of the process: the benchmarks' per-CPU-second rates,
// which on a shared machine mean more than wall-clock rates.
#pragma once

#include <ctime>

namespace blast::bench {

inline double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace blast::bench
