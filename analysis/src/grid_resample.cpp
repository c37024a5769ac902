#include "ballast/analysis/grid_resample.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/series_checks.h"
#include "ballast/analysis/statistics.h"

namespace ballast::analysis {

GridSeries resample_on_grid(std::span<const double> x, std::span<const double> y, double step) {
  require_paired(x, "abscissa", y, "ordinate");
  if (!(step > 0) || !std::isfinite(step))
    throw AnalysisError("grid step must be a positive number, got " + std::to_string(step));
  std::vector<double> xs, ys;  // the strictly increasing record of x
  for (std::size_t k = 0; k < x.size(); ++k)
    if (xs.empty() || x[k] > xs.back()) xs.push_back(x[k]), ys.push_back(y[k]);
  const double first_q = std::max(0.0, std::ceil(xs.front() / step));
  const double last_q = std::floor(xs.back() / step);
  if (last_q < first_q)
    throw AnalysisError("no grid point of step " + std::to_string(step) + " lies in the abscissa's range " +
                        std::to_string(xs.front()) + " .. " + std::to_string(xs.back()));
  GridSeries out;
  out.first = static_cast<std::size_t>(first_q);
  out.values.resize(static_cast<std::size_t>(last_q - first_q) + 1);
  std::size_t k = 0;
  for (std::size_t q = 0; q < out.values.size(); ++q) {
    const double g = static_cast<double>(out.first + q) * step;
    while (k + 2 < xs.size() && xs[k + 1] < g) ++k;
    if (xs.size() == 1) {
      out.values[q] = ys[0];
      continue;
    }
    const double w = std::clamp((g - xs[k]) / (xs[k + 1] - xs[k]), 0.0, 1.0);
    out.values[q] = ys[k] + w * (ys[k + 1] - ys[k]);
  }
  return out;
}

GridMedian grid_median(const std::vector<GridSeries>& series) {
  if (series.empty()) throw AnalysisError("grid median of no series");
  std::size_t first = series.front().first, end = series.front().end();
  for (const GridSeries& s : series) first = std::min(first, s.first), end = std::max(end, s.end());
  GridMedian out;
  out.median.first = first;
  out.median.values.resize(end - first);
  out.contributors.resize(end - first);
  std::vector<double> column;
  for (std::size_t q = first; q < end; ++q) {
    column.clear();
    for (const GridSeries& s : series)
      if (q >= s.first && q < s.end()) column.push_back(s.values[q - s.first]);
    if (column.empty()) throw AnalysisError("grid point " + std::to_string(q) + " is covered by no series");
    out.median.values[q - first] = median(column);
    out.contributors[q - first] = static_cast<double>(column.size());
  }
  return out;
}

}  // namespace ballast::analysis
