#pragma once
// Loops over fewer items than these run on one thread: starting a parallel region and meeting at
// its barrier costs microseconds, more than a small scene's whole step (and far more when the cores
// are shared with other work, as OpenMP threads then wait for a descheduled partner). Results do
// not depend on these settings; tests lower them to run small scenes through the parallel paths.
// balance_by_cost chooses how threads split the contact pass (PairList::cost); dem-bench --split
// times both ways.
// A loop below its threshold does not enter OpenMP at all (on_team, for_each_index,
// max_over_indices): libgomp ends every parallel region with a futex system call, even one whose
// `if` clause left it a single thread, and a tiny-box diagnosis (one engine per core) spent 29 % of
// its samples in libgomp and the kernel (perf, 2026-12-17).
#include <algorithm>
#include <cstddef>

#include <omp.h>

namespace ballast::dem {

inline constexpr std::ptrdiff_t min_parallel_pairs = 2048;  // cheap items: pairs, sphere checks
inline constexpr std::ptrdiff_t min_parallel_bodies = 256;  // ~10x the work: clumps, list rows

struct ParallelThresholds {
  std::ptrdiff_t pairs = min_parallel_pairs;
  std::ptrdiff_t bodies = min_parallel_bodies;
  bool balance_by_cost = true;
};

inline ParallelThresholds& parallel_thresholds() {
  static ParallelThresholds thresholds;
  return thresholds;
}

// body(thread, threads) on each thread of a team, or once as (0, 1) on this thread.
template <class Body>
void on_team(bool parallel, const Body& body) {
  if (!parallel) {
    body(std::size_t{0}, std::size_t{1});
    return;
  }
#pragma omp parallel
  body(static_cast<std::size_t>(omp_get_thread_num()), static_cast<std::size_t>(omp_get_num_threads()));
}

// body(i) for i in [0, n), shared statically on a team when parallel.
template <class Body>
void for_each_index(std::ptrdiff_t n, bool parallel, const Body& body) {
  if (!parallel) {
    for (std::ptrdiff_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) body(i);
}

// The largest body(i) over [0, n), and 0 if there is none larger.
template <class Body>
double max_over_indices(std::ptrdiff_t n, bool parallel, const Body& body) {
  double m = 0;
  if (!parallel) {
    for (std::ptrdiff_t i = 0; i < n; ++i) m = std::max(m, body(i));
    return m;
  }
#pragma omp parallel for schedule(static) reduction(max : m)
  for (std::ptrdiff_t i = 0; i < n; ++i) m = std::max(m, body(i));
  return m;
}

}  // namespace ballast::dem
