#pragma once
// The diagnosis said as a DEM user would say it, e.g.
//   "reloading branches at high force (60-95 % of the top load): slope 280 kN/mm recorded, 350 kN/mm
//    simulated (-3.8 x scatter). Best explanation: contact_yielding, explains 85 %; next:
//    frame_compliance, 20 %."
#include <string>

#include "ballast/analysis/diagnosis/attribution.h"

namespace ballast::analysis::diagnosis {

// One line per feature outside the scatter (|t| > t_threshold), largest first, at most max_lines,
// then the ranking (or why there is no finding).
std::string in_words(const std::vector<Residual>& residuals, const Ranking& ranking, std::size_t max_lines = 6,
                     double t_threshold = 3.0);

}  // namespace ballast::analysis::diagnosis
