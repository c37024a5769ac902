#include "ballast/analysis/shear_median.h"

#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/grid_resample.h"
#include "ballast/analysis/series_checks.h"

namespace ballast::analysis {
namespace {

std::vector<double> from_start(std::span<const double> v, bool zero) {
  std::vector<double> out(v.begin(), v.end());
  if (zero)
    for (double& x : out) x -= v[0];
  return out;
}

// The median of one channel over all tests, on the grid given by their shear paths.
GridMedian channel_median(const std::vector<std::vector<double>>& xs,
                          const std::vector<std::vector<double>>& ys, double step) {
  std::vector<GridSeries> on_grid;
  for (std::size_t k = 0; k < xs.size(); ++k) on_grid.push_back(resample_on_grid(xs[k], ys[k], step));
  return grid_median(on_grid);
}

}  // namespace

ShearMedian shear_median(const std::vector<ShearSeries>& tests, const ShearMedianOptions& options) {
  if (tests.empty()) throw AnalysisError("shear median of no tests");
  bool all_have_normal_force = true;
  std::vector<std::vector<double>> xs, forces, verticals, normals;
  for (std::size_t k = 0; k < tests.size(); ++k) {
    const ShearSeries& t = tests[k];
    const std::string name = "shear test " + std::to_string(k);
    require_paired(t.shear_path, name + " shear path", t.shear_force, name + " shear force");
    require_paired(t.shear_path, name + " shear path", t.vertical_path, name + " vertical path");
    if (t.normal_force.empty())
      all_have_normal_force = false;
    else
      require_paired(t.shear_path, name + " shear path", t.normal_force, name + " normal force");
    xs.push_back(from_start(t.shear_path, options.zero_at_start));
    forces.emplace_back(t.shear_force.begin(), t.shear_force.end());
    verticals.push_back(from_start(t.vertical_path, options.zero_at_start));
    normals.emplace_back(t.normal_force.begin(), t.normal_force.end());
  }
  const GridMedian force = channel_median(xs, forces, options.step);
  ShearMedian out;
  out.shear_force = force.median.values;
  out.contributors = force.contributors;
  out.vertical_path = channel_median(xs, verticals, options.step).median.values;
  if (all_have_normal_force) out.normal_force = channel_median(xs, normals, options.step).median.values;
  for (std::size_t q = 0; q < out.shear_force.size(); ++q)
    out.shear_path.push_back(static_cast<double>(force.median.first + q) * options.step);
  return out;
}

}  // namespace ballast::analysis
