#include "ballast/analysis/compression_metrics.h"

#include <algorithm>
#include <functional>
#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/line_fit.h"
#include "ballast/analysis/series_checks.h"

namespace ballast::analysis {
namespace {

// Path where the branch's force first reaches `level`, linear between the straddling samples.
double path_at_first_crossing(std::span<const double> force, std::span<const double> path, const LoadingCycle& c,
                              double level) {
  for (std::size_t k = c.trough; k <= c.peak; ++k) {
    if (force[k] < level) continue;
    if (k == c.trough) return path[k];
    const double w = (level - force[k - 1]) / (force[k] - force[k - 1]);
    return path[k - 1] + w * (path[k] - path[k - 1]);
  }
  throw AnalysisError("loading branch " + std::to_string(c.trough) + ".." + std::to_string(c.peak) +
                      " never reaches " + std::to_string(level) + " N");
}

}  // namespace

double loading_stiffness(std::span<const double> force, std::span<const double> path,
                         const std::vector<LoadingCycle>& cycles, double force_lo, double force_hi,
                         std::vector<std::optional<double>>* per_branch) {
  require_paired(force, "normal force", path, "vertical path");
  std::vector<SampleGroup> groups;
  for (const LoadingCycle& c : cycles) {
    SampleGroup g;
    for (std::size_t k = c.trough; k <= c.peak; ++k)
      if (force[k] >= force_lo && force[k] <= force_hi) g.x.push_back(path[k]), g.y.push_back(force[k]);
    if (per_branch) {
      const bool fittable = g.x.size() >= 2 && std::adjacent_find(g.x.begin(), g.x.end(),
                                                                  std::not_equal_to<>()) != g.x.end();
      per_branch->push_back(fittable ? std::optional<double>(fit_line(g.x, g.y).slope) : std::nullopt);
    }
    groups.push_back(std::move(g));
  }
  try {
    return common_slope(groups);
  } catch (const AnalysisError&) {
    throw AnalysisError("B: no loading branch has two samples with different paths between " +
                        std::to_string(force_lo) + " N and " + std::to_string(force_hi) + " N");
  }
}

CompressionMetrics compression_metrics(std::span<const double> force, std::span<const double> path,
                                       const CompressionSettings& s) {
  require_paired(force, "normal force", path, "vertical path");
  CompressionMetrics m;
  m.cycles = detect_loading_cycles(force, s.cycles);
  m.stiffness = loading_stiffness(force, path, m.cycles, s.force_lo, s.force_hi, &m.branch_stiffness);
  for (const LoadingCycle& c : m.cycles) m.settlement_points.push_back(path_at_first_crossing(force, path, c, s.settlement_force));
  for (std::size_t k = 1; k < m.settlement_points.size(); ++k)
    m.settlements.push_back(m.settlement_points[k] - m.settlement_points[k - 1]);
  const LoadingCycle& first = m.cycles.front();
  m.initial_path = path_at_first_crossing(force, path, first, s.initial_peak_fraction * force[first.peak]) - path[0];
  return m;
}

}  // namespace ballast::analysis
