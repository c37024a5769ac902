#include "ballast/analysis/diagnosis/residuals.h"

#include <cmath>
#include <numeric>

namespace ballast::analysis::diagnosis {
Moments moments(const std::vector<double>& v) {
  Moments m;
  m.n = v.size();
  m.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(m.n);
  double ss = 0;
  for (double x : v) ss += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(ss / static_cast<double>(m.n - 1));
  return m;
}

std::vector<Residual> residuals(const FeatureTable& measured, const FeatureTable& simulated,
                                const ResidualSettings& settings) {
  std::vector<Residual> out;
  for (const auto& [key, values] : measured) {
    const auto sim = simulated.find(key);
    if (values.size() < 2 || sim == simulated.end() || sim->second.size() < 2) continue;
    const Moments m = moments(values), s = moments(sim->second);
    const double floor = settings.floor_fraction * std::abs(m.mean);
    const double sd_m = std::max(m.sd, floor), sd_s = std::max(s.sd, floor);
    Residual r;
    r.key = key;
    r.measured = m.mean;
    r.simulated = s.mean;
    r.scatter = sd_m;
    r.standard_error = std::sqrt(sd_m * sd_m / static_cast<double>(m.n) + sd_s * sd_s / static_cast<double>(s.n));
    if (!(r.standard_error > 0)) continue;  // a feature that is zero everywhere says nothing
    r.in_scatter = (m.mean - s.mean) / sd_m;
    r.t = (m.mean - s.mean) / r.standard_error;
    out.push_back(r);
  }
  return out;
}

double chi_square(const std::vector<Residual>& r) {
  double sum = 0;
  for (const Residual& x : r) sum += x.t * x.t;
  return sum;
}

double chi_square_with_weights_of(const std::vector<Residual>& reference, const FeatureTable& simulated) {
  double sum = 0;
  for (const Residual& r : reference) {
    const auto sim = simulated.find(r.key);
    double t = r.t;
    if (sim != simulated.end() && !sim->second.empty()) t = (r.measured - moments(sim->second).mean) / r.standard_error;
    sum += t * t;
  }
  return sum;
}

}  // namespace ballast::analysis::diagnosis
