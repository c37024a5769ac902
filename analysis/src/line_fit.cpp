#include "ballast/analysis/line_fit.h"

#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/series_checks.h"

namespace ballast::analysis {
namespace {

struct Moments {
  double sxx = 0, sxy = 0;
};

// Centred sums, which keep the fit accurate for paths of a few micrometres on a large offset.
Moments centred_moments(std::span<const double> x, std::span<const double> y, double& mean_x, double& mean_y) {
  mean_x = mean_y = 0;
  for (std::size_t k = 0; k < x.size(); ++k) mean_x += x[k], mean_y += y[k];
  mean_x /= static_cast<double>(x.size());
  mean_y /= static_cast<double>(y.size());
  Moments m;
  for (std::size_t k = 0; k < x.size(); ++k) {
    m.sxx += (x[k] - mean_x) * (x[k] - mean_x);
    m.sxy += (x[k] - mean_x) * (y[k] - mean_y);
  }
  return m;
}

}  // namespace

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  require_paired(x, "line fit x", y, "line fit y");
  if (x.size() < 2) throw AnalysisError("line fit needs at least 2 samples, got " + std::to_string(x.size()));
  double mx = 0, my = 0;
  const Moments m = centred_moments(x, y, mx, my);
  if (m.sxx == 0) throw AnalysisError("line fit: x is constant, the slope is undefined");
  const double slope = m.sxy / m.sxx;
  return {slope, my - slope * mx, x.size()};
}

double common_slope(const std::vector<SampleGroup>& groups) {
  Moments total;
  for (const SampleGroup& g : groups) {
    if (g.x.empty()) continue;
    require_paired(g.x, "line fit x", g.y, "line fit y");
    double mx = 0, my = 0;
    const Moments m = centred_moments(g.x, g.y, mx, my);
    total.sxx += m.sxx;
    total.sxy += m.sxy;
  }
  if (total.sxx == 0) throw AnalysisError("common slope: no group has two distinct x values");
  return total.sxy / total.sxx;
}

}  // namespace ballast::analysis
