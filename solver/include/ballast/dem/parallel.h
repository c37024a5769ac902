#pragma once
// Loops over fewer items than these run on one thread: starting a parallel region and meeting at
// its barrier costs microseconds, more than a small scene's whole step (and far more when the cores
// are shared with other work, as OpenMP threads then wait for a descheduled partner). Results do
// not depend on these settings; tests lower them to run small scenes through the parallel paths.
// balance_by_cost chooses how threads split the contact pass (PairList::cost); dem-bench --split
// times both ways.
#include <cstddef>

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

}  // namespace ballast::dem
