#pragma once
// CPU time of the calling thread (internal to src/): the Simulation's cpu_time_s and each
// run of a batch.
#include <time.h>

namespace mslv::detail {

inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace mslv::detail
