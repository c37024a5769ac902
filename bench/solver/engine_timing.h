#pragma once
// Wall and processor time of a block of work, and the process's peak memory.
#include <sys/resource.h>
#include <time.h>

#include <chrono>

namespace ballast::dem::bench {

struct Timing {
  double wall = 0;  // s
  double cpu = 0;   // s, all threads of this process
};

inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

template <class F>
Timing timed(F&& work) {
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  work();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(), cpu_seconds() - c0};
}

inline double peak_memory_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux reports kB
}

}  // namespace ballast::dem::bench
