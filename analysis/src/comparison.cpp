#include "ballast/analysis/comparison.h"

#include <algorithm>
#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/relative_error.h"
#include "ballast/analysis/series_checks.h"

namespace ballast::analysis {
namespace {

// y(x) at `at`, x increasing; `at` inside [x.front(), x.back()].
double interpolate(std::span<const double> x, std::span<const double> y, double at, std::size_t& k) {
  while (k + 2 < x.size() && x[k + 1] < at) ++k;
  if (x.size() == 1 || x[k + 1] == x[k]) return y[k];
  const double w = std::clamp((at - x[k]) / (x[k + 1] - x[k]), 0.0, 1.0);
  return y[k] + w * (y[k + 1] - y[k]);
}

void require_curve(const ShearCurve& c, const char* name) {
  const std::string n(name);
  require_paired(c.shear_path, n + " shear path", c.dilation, n + " dilation");
  require_paired(c.shear_path, n + " shear path", c.shear_force, n + " shear force");
  for (std::size_t k = 1; k < c.shear_path.size(); ++k)
    if (c.shear_path[k] < c.shear_path[k - 1])
      throw AnalysisError(n + " shear path decreases at sample " + std::to_string(k) +
                          " (expected a median curve on an increasing grid)");
}

}  // namespace

CompressionComparison compare_compression(const ForcePathSeries& experiment, const ForcePathSeries& simulation,
                                          const TimeShiftOptions& options) {
  require_paired(experiment.force, "measured normal force", experiment.path, "measured vertical path");
  const AlignedTest sim = align_to_reference(simulation, experiment.force, options);
  std::vector<double> measured(experiment.path.begin(), experiment.path.end());
  if (options.zero_paths)
    for (double& p : measured) p -= experiment.path[0];
  return {relative_error(measured, sim.path), sim.dtw_distance, sim.path};
}

ShearComparison compare_shear(const ShearCurve& experiment, const ShearCurve& simulation) {
  require_curve(experiment, "measured");
  require_curve(simulation, "simulated");
  const double x_end = std::min(experiment.shear_path.back(), simulation.shear_path.back());
  const double x_start = std::max(experiment.shear_path.front(), simulation.shear_path.front());
  std::vector<double> v_exp, v_sim, f_exp, f_sim;
  std::size_t k = 0;
  for (std::size_t q = 0; q < experiment.shear_path.size(); ++q) {
    const double x = experiment.shear_path[q];
    if (x < x_start || x > x_end) continue;
    std::size_t k_dilation = k;  // both channels share the abscissa, so the same bracket
    v_sim.push_back(interpolate(simulation.shear_path, simulation.dilation, x, k_dilation));
    f_sim.push_back(interpolate(simulation.shear_path, simulation.shear_force, x, k));
    v_exp.push_back(experiment.dilation[q]);
    f_exp.push_back(experiment.shear_force[q]);
  }
  if (v_exp.empty()) throw AnalysisError("measured and simulated shear curves do not overlap in shear path");
  return {relative_error(v_exp, v_sim), relative_error(f_exp, f_sim), x_end, v_exp.size()};
}

}  // namespace ballast::analysis
