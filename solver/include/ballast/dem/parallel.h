#pragma once
// Loops over fewer items than parallel_sizes.h gives run on one thread; results do not depend on
// these settings; tests lower them to run small scenes through the parallel paths.
// balance_by_cost chooses how threads first split the contact pass (PairList::cost);
// balance_by_clock lets the splits of the step's big loops follow the threads' times
// (share_balance.h). dem-bench --split times the ways side by side.
// A loop below its threshold does not enter OpenMP at all (on_team, for_shares,
// max_over_shares): libgomp ends every parallel region with a futex system call, even one whose
// `if` clause left it a single thread, and a tiny-box diagnosis (one engine per core) spent 29 % of
// its samples in libgomp and the kernel (perf, 2026-12-17).
#include <algorithm>
#include <chrono>
#include <cstddef>

#include <omp.h>

#include "ballast/dem/parallel_sizes.h"
#include "ballast/dem/share_balance.h"

namespace ballast::dem {

struct ParallelThresholds {
  std::ptrdiff_t pairs = min_parallel_pairs;
  std::ptrdiff_t bodies = min_parallel_bodies;
  bool balance_by_cost = true;
  bool balance_by_clock = true;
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

// on_team whose threads time their work, and `balance` then moves its split (share_balance.h); the
// body reads its share from `balance`.
template <class Body>
void on_balanced_team(bool parallel, ShareBalance& balance, const Body& body) {
  std::size_t team = 1;
  on_team(parallel, [&](std::size_t t, std::size_t threads) {
    const auto start = std::chrono::steady_clock::now();
    body(t, threads);
    balance.record(t, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (t == 0) team = threads;
  });
  if (parallel && parallel_thresholds().balance_by_clock) balance.update(team);
}

// Where share k of `threads` equal contiguous shares of [0, n) starts (k = threads: n).
inline std::ptrdiff_t share_start(std::ptrdiff_t n, std::size_t k, std::size_t threads) {
  return static_cast<std::ptrdiff_t>(static_cast<std::size_t>(n) * k / threads);
}

// body(begin, end) on contiguous shares of [0, n), one per thread of a team, or once as (0, n).
// The loop lives in the body, which the compiler then sees whole, rather than one call of the body
// per element.
template <class Body>
void for_shares(std::ptrdiff_t n, bool parallel, const Body& body) {
  on_team(parallel, [&](std::size_t t, std::size_t threads) {
    body(share_start(n, t, threads), share_start(n, t + 1, threads));
  });
}

// for_shares with the shares of `balance`, moved after each run towards equal times.
template <class Body>
void for_balanced_shares(std::ptrdiff_t n, bool parallel, ShareBalance& balance, const Body& body) {
  on_balanced_team(parallel, balance, [&](std::size_t t, std::size_t threads) {
    const auto size = static_cast<std::size_t>(n);
    body(static_cast<std::ptrdiff_t>(balance.start(size, t, threads)),
         static_cast<std::ptrdiff_t>(balance.start(size, t + 1, threads)));
  });
}

// The largest of body(begin, end) over for_shares' shares of [0, n).
template <class Body>
double max_over_shares(std::ptrdiff_t n, bool parallel, const Body& body) {
  if (!parallel) return body(std::ptrdiff_t{0}, n);
  double m = 0;
#pragma omp parallel reduction(max : m)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num()), threads = static_cast<std::size_t>(omp_get_num_threads());
    m = std::max(m, body(share_start(n, t, threads), share_start(n, t + 1, threads)));
  }
  return m;
}

}  // namespace ballast::dem
