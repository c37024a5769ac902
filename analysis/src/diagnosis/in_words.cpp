#include "ballast/analysis/diagnosis/in_words.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace ballast::analysis::diagnosis {

std::string in_words(const std::vector<Residual>& residuals, const Ranking& ranking, std::size_t max_lines,
                     double t_threshold) {
  std::vector<const Residual*> outside;
  for (const Residual& r : residuals)
    if (std::abs(r.t) > t_threshold) outside.push_back(&r);
  std::sort(outside.begin(), outside.end(),
            [](const Residual* a, const Residual* b) { return std::abs(a->in_scatter) > std::abs(b->in_scatter); });
  std::ostringstream out;
  out << std::setprecision(3);
  if (outside.empty()) out << "No feature differs by more than the scatter between repeats.\n";
  for (std::size_t k = 0; k < std::min(outside.size(), max_lines); ++k) {
    const Residual& r = *outside[k];
    const FeatureDescription d = describe_feature(r.key);
    out << "- " << d.phase << ": " << d.what << " " << r.measured * d.to_unit << " " << d.unit << " recorded, "
        << r.simulated * d.to_unit << " " << d.unit << " simulated (" << std::showpos << r.in_scatter
        << std::noshowpos << " x scatter, t = " << r.t << ")\n";
  }
  if (outside.size() > max_lines) out << "- and " << outside.size() - max_lines << " more features outside the scatter\n";
  if (!ranking.finding) {
    out << "No finding: " << ranking.reason << ".\n";
    return out.str();
  }
  out << "Best explanation: " << ranking.candidates.front().mechanism << ", explains " << std::fixed
      << std::setprecision(0) << 100 * ranking.candidates.front().explained << " %";
  if (ranking.candidates.size() > 1)
    out << "; next: " << ranking.candidates[1].mechanism << ", " << 100 * std::max(0.0, ranking.candidates[1].explained)
        << " %";
  out << ".\n";
  return out.str();
}

}  // namespace ballast::analysis::diagnosis
