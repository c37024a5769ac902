#include "ballast/analysis/loading_cycles.h"

#include <algorithm>
#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/series_checks.h"

namespace ballast::analysis {

std::vector<LoadingCycle> detect_loading_cycles(std::span<const double> force, const CycleDetection& d) {
  require_series(force, "normal force");
  if (!(0 < d.low_fraction && d.low_fraction < d.high_fraction && d.high_fraction < 1))
    throw AnalysisError("cycle detection needs 0 < low_fraction < high_fraction < 1");
  const auto [lo_it, hi_it] = std::minmax_element(force.begin(), force.end());
  const double range = *hi_it - *lo_it;
  if (range == 0) throw AnalysisError("normal force is constant: no loading cycle");
  const double high = *lo_it + d.high_fraction * range, low = *lo_it + d.low_fraction * range;

  std::vector<LoadingCycle> cycles;
  bool above = false;
  std::size_t search_from = 0;  // troughs are looked for after the previous peak
  for (std::size_t k = 0; k < force.size(); ++k) {
    if (!above && force[k] >= high) {
      above = true;
      const auto trough = std::min_element(force.begin() + search_from, force.begin() + k + 1);
      cycles.push_back({static_cast<std::size_t>(trough - force.begin()), k});
    } else if (above && force[k] <= low) {
      above = false;
      search_from = cycles.back().peak;
    }
    if (above && force[k] > force[cycles.back().peak]) cycles.back().peak = k;
  }
  return cycles;
}

}  // namespace ballast::analysis
