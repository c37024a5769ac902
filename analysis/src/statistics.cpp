#include "ballast/analysis/statistics.h"

#include <algorithm>
#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/series_checks.h"

namespace ballast::analysis {

double median(std::span<const double> values) {
  require_series(values, "values for a median");
  std::vector<double> v(values.begin(), values.end());
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double upper = v[mid];
  return (*std::max_element(v.begin(), v.begin() + mid) + upper) / 2;
}

std::vector<double> pointwise_median(const std::vector<std::vector<double>>& series) {
  if (series.empty()) throw AnalysisError("pointwise median of no series");
  const std::size_t n = series.front().size();
  for (std::size_t s = 0; s < series.size(); ++s)
    if (series[s].size() != n)
      throw AnalysisError("pointwise median: series " + std::to_string(s) + " has " +
                          std::to_string(series[s].size()) + " samples, series 0 has " + std::to_string(n) +
                          " (expected equal lengths)");
  std::vector<double> out(n), column(series.size());
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t s = 0; s < series.size(); ++s) column[s] = series[s][k];
    out[k] = median(column);
  }
  return out;
}

}  // namespace ballast::analysis
