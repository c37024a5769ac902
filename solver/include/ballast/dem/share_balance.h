#pragma once
// Where the threads of a team split one loop of every step, moved after each run of the loop
// towards equal times per thread. A split fixed in advance (equal counts, or equal estimated cost)
// left one thread of two waiting for the other 8-10 % of the contact pass and of the integrator,
// and half of the wall pass, on dem-bench's packing (timed per thread, 2026-12-24): the work per
// item varies in ways no estimate knows (which pairs touch now, which clumps have wall contacts,
// what else the core is running). Results never depend on the split: every item's work and every
// sum's order are fixed by the lists. Only the waiting does, so a split may follow the clock.
#include <array>
#include <cstddef>

namespace ballast::dem {

class ShareBalance {
 public:
  // Teams larger than this keep equal shares.
  static constexpr std::size_t max_threads = 64;

  // The fraction of the work before share k of `threads` (0 at k = 0, 1 at k = threads).
  double boundary(std::size_t k, std::size_t threads) const {
    if (threads != threads_ || k >= threads) return k >= threads ? 1.0 : static_cast<double>(k) / static_cast<double>(threads);
    return bound_[k];
  }
  // Where share k of `threads` starts in [0, n) (n at k = threads); k n / threads until the clock has
  // moved a boundary.
  std::size_t start(std::size_t n, std::size_t k, std::size_t threads) const {
    if (k >= threads) return n;
    if (threads != threads_) return n * k / threads;
    return static_cast<std::size_t>(bound_[k] * static_cast<double>(n));
  }
  // Thread t of the team spent `seconds` on its share; each thread writes only its own entry.
  void record(std::size_t t, double seconds) {
    if (t < max_threads) seconds_[t] = seconds;
  }
  // After the team has met: each share moves part of the way to the size that the threads' measured
  // speeds (share / time) would have finished at the same moment.
  void update(std::size_t threads);

 private:
  std::size_t threads_ = 0;                 // the team the boundaries are for; 0: equal shares
  std::array<double, max_threads> bound_{};  // bound_[k]: start of share k, bound_[0] = 0
  std::array<double, max_threads> seconds_{};
};

}  // namespace ballast::dem
