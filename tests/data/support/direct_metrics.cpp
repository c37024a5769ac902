#include "direct_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ballast::data::testing {

double median(std::vector<double> v) {
  if (v.empty()) throw std::invalid_argument("median of nothing");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Pointwise median over repeats sharing the sampling (same speed, same start), up to the shortest.
std::vector<double> pointwise_median(const std::vector<Recording>& repeats, const char* channel_name) {
  std::size_t n = repeats.front().length();
  for (const auto& r : repeats) n = std::min(n, r.length());
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> v;
    for (const auto& r : repeats) v.push_back(r.values(channel_name)[i]);
    out[i] = median(v);
  }
  return out;
}

double dilation_from(const std::vector<double>& x, const std::vector<double>& settlement, double lo, double hi) {
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= lo && x[i] <= hi) xs.push_back(x[i]), ys.push_back(-settlement[i]);
  return std::atan(slope(xs, ys));
}

double friction_from(const std::vector<double>& x, const std::vector<double>& fs, double normal, double lo, double hi) {
  std::vector<double> v;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= lo && x[i] <= hi) v.push_back(fs[i]);
  return std::atan(median(v) / normal);
}

}  // namespace

std::vector<std::vector<std::size_t>> loading_branches(const Recording& r) {
  const auto& f = r.values(channel::normal_force);
  const double top = *std::max_element(f.begin(), f.end());
  std::vector<std::vector<std::size_t>> branches;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= f.size(); ++i) {
    const bool cycle_ends = i == f.size() || (f[i] < 0.5 * top && i > start && f[i - 1] >= 0.5 * top);
    if (!cycle_ends) continue;
    const auto peak = std::max_element(f.begin() + long(start), f.begin() + long(i)) - f.begin();
    std::vector<std::size_t> branch;
    for (std::size_t k = start; k <= std::size_t(peak); ++k) branch.push_back(k);
    if (f[std::size_t(peak)] > 0.9 * top) branches.push_back(branch);
    start = i;
  }
  return branches;
}

double loading_slope(const Recording& r, const std::vector<std::size_t>& branch, double f_lo, double f_hi) {
  const auto& f = r.values(channel::normal_force);
  const auto& p = r.values(channel::vertical_path);
  std::vector<double> x, y;
  for (std::size_t k : branch)
    if (f[k] >= f_lo && f[k] <= f_hi) x.push_back(p[k]), y.push_back(f[k]);
  return slope(x, y);
}

double loading_slope(const Recording& r, double f_lo, double f_hi) {
  double sum = 0;
  const auto branches = loading_branches(r);
  for (const auto& b : branches) sum += loading_slope(r, b, f_lo, f_hi);
  return sum / double(branches.size());
}

std::vector<double> path_at_force(const Recording& r, double force) {
  const auto& f = r.values(channel::normal_force);
  const auto& p = r.values(channel::vertical_path);
  std::vector<double> out;
  for (const auto& b : loading_branches(r))
    for (std::size_t j = 1; j < b.size(); ++j) {
      const std::size_t a = b[j - 1], c = b[j];
      if (f[a] < force && f[c] >= force) {
        out.push_back(p[a] + (p[c] - p[a]) * (force - f[a]) / (f[c] - f[a]));
        break;
      }
    }
  return out;
}

double dilation_angle(const Recording& r, double lo, double hi) {
  return dilation_from(r.values(channel::shear_path), r.values(channel::vertical_path), lo, hi);
}

double friction_angle(const Recording& r, double lo, double hi) {
  return friction_from(r.values(channel::shear_path), r.values(channel::shear_force), r.meta.normal_load, lo, hi);
}

double friction_angle_of_median(const std::vector<Recording>& repeats, double lo, double hi) {
  return friction_from(pointwise_median(repeats, channel::shear_path), pointwise_median(repeats, channel::shear_force),
                       repeats.front().meta.normal_load, lo, hi);
}

double dilation_angle_of_median(const std::vector<Recording>& repeats, double lo, double hi) {
  return dilation_from(pointwise_median(repeats, channel::shear_path), pointwise_median(repeats, channel::vertical_path),
                       lo, hi);
}

}  // namespace ballast::data::testing
