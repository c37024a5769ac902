#include "ballast/analysis/shear_metrics.h"

#include <cmath>
#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/line_fit.h"
#include "ballast/analysis/series_checks.h"
#include "ballast/analysis/statistics.h"

namespace ballast::analysis {
namespace {

std::string window_text(const ShearWindow& w) {
  return std::to_string(w.lo * 1e3) + " and " + std::to_string(w.hi * 1e3) + " mm of shear path";
}

}  // namespace

std::vector<double> dilation_of(std::span<const double> vertical_path) {
  require_series(vertical_path, "vertical path");
  std::vector<double> out(vertical_path.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = vertical_path[0] - vertical_path[k];
  return out;
}

double dilation_angle(std::span<const double> shear_path, std::span<const double> dilation, const ShearWindow& w) {
  require_paired(shear_path, "shear path", dilation, "dilation");
  std::vector<double> x, y;
  for (std::size_t k = 0; k < shear_path.size(); ++k)
    if (shear_path[k] >= w.lo && shear_path[k] <= w.hi) x.push_back(shear_path[k]), y.push_back(dilation[k]);
  if (x.size() < 2)
    throw AnalysisError("psi: fewer than 2 samples between " + window_text(w) + " (test stopped early?)");
  return std::atan(fit_line(x, y).slope);
}

double secant_friction_angle(std::span<const double> shear_path, std::span<const double> shear_force,
                             double normal_load, const ShearWindow& w) {
  require_paired(shear_path, "shear path", shear_force, "shear force");
  if (!(normal_load > 0)) throw AnalysisError("phi: normal load must be positive, got " + std::to_string(normal_load));
  std::vector<double> f;
  for (std::size_t k = 0; k < shear_path.size(); ++k)
    if (shear_path[k] >= w.lo && shear_path[k] <= w.hi) f.push_back(shear_force[k]);
  if (f.empty()) throw AnalysisError("phi: no sample between " + window_text(w) + " (test stopped early?)");
  return std::atan(median(f) / normal_load);
}

}  // namespace ballast::analysis
