#include "ballast/dem/share_balance.h"

#include <algorithm>

namespace ballast::dem {

void ShareBalance::update(std::size_t threads) {
  if (threads < 2 || threads > max_threads) return;
  if (threads_ != threads) {  // the times were measured on equal shares
    threads_ = threads;
    for (std::size_t k = 0; k < threads; ++k) bound_[k] = static_cast<double>(k) / static_cast<double>(threads);
  }
  std::array<double, max_threads> share{}, speed{};
  double total_speed = 0;
  for (std::size_t k = 0; k < threads; ++k) {
    share[k] = boundary(k + 1, threads) - bound_[k];
    if (!(seconds_[k] > 0) || !(share[k] > 0)) return;  // nothing measured: keep the split
    speed[k] = share[k] / seconds_[k];
    total_speed += speed[k];
  }
  // Half the way to the balanced share, but a step's move is capped: one thread descheduled for a
  // moment would otherwise hand the next steps a split far off balance. dem-bench's packing wants
  // thread 0 to take 47 % of the contact pass, 52 % of the clumps and 66 % of the wall pairs (timed
  // per thread on equal shares): at most 16 steps of a run's 10^5-10^6.
  const double cap = 0.02 / static_cast<double>(threads), least = 0.25 / static_cast<double>(threads);
  double sum = 0;
  for (std::size_t k = 0; k < threads; ++k) {
    share[k] += std::clamp(0.5 * (speed[k] / total_speed - share[k]), -cap, cap);
    sum += share[k];
  }
  // Every thread keeps a quarter of an equal share, taken from the largest.
  std::size_t largest = 0;
  double deficit = 0;
  for (std::size_t k = 0; k < threads; ++k) {
    share[k] /= sum;
    if (share[k] > share[largest]) largest = k;
    if (share[k] < least) {
      deficit += least - share[k];
      share[k] = least;
    }
  }
  share[largest] -= deficit;
  double at = 0;
  for (std::size_t k = 0; k < threads; ++k) {
    bound_[k] = at;
    at += share[k];
  }
}

}  // namespace ballast::dem
