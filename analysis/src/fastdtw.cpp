#include <algorithm>

#include "ballast/analysis/dtw.h"
#include "ballast/analysis/error.h"
#include "ballast/analysis/series_checks.h"

namespace ballast::analysis {
namespace {

// Means of consecutive pairs; an odd last sample is dropped, as in the python package.
std::vector<double> halve(std::span<const double> s) {
  std::vector<double> out(s.size() / 2);
  for (std::size_t q = 0; q < out.size(); ++q) out[q] = (s[2 * q] + s[2 * q + 1]) / 2;
  return out;
}

DtwResult refine(std::span<const double> x, std::span<const double> y, std::size_t radius,
                 const DtwOptions& options) {
  if (x.size() < radius + 2 || y.size() < radius + 2) return dtw(x, y, options);
  const std::vector<double> xc = halve(x), yc = halve(y);
  const DtwResult coarse = refine(xc, yc, radius, options);
  return dtw(x, y, project_window(coarse.path, x.size(), y.size(), radius), options);
}

}  // namespace

WarpingWindow project_window(const WarpingPath& coarse_path, std::size_t rows, std::size_t columns,
                             std::size_t radius) {
  if (coarse_path.empty()) throw AnalysisError("FastDTW projection of an empty coarse path");
  const std::size_t coarse_rows = coarse_path.back().i + 1;
  std::vector<std::size_t> path_lo(coarse_rows, columns), path_hi(coarse_rows, 0);
  for (const PathPoint& p : coarse_path) {
    path_lo[p.i] = std::min(path_lo[p.i], p.j);
    path_hi[p.i] = std::max(path_hi[p.i], p.j);
  }
  WarpingWindow w = full_window(rows, columns);
  for (std::size_t row = 0; row < rows; ++row) {
    const std::size_t c = row / 2;
    const std::size_t previous_lo = row == 0 ? 0 : w.lo[row - 1];
    if (c >= coarse_rows + radius) {  // only with radius 0 and an odd number of rows
      w.lo[row] = previous_lo;
      w.hi[row] = columns - 1;
      continue;
    }
    // The coarse path's rows within `radius` of c span columns path_lo[..]..path_hi[..], since the
    // path is monotone; widen by `radius` and map each coarse column to its two fine columns.
    const std::size_t lo_c = path_lo[c > radius ? c - radius : 0];
    const std::size_t hi_c = path_hi[std::min(c + radius, coarse_rows - 1)] + radius;
    const std::size_t lo = lo_c > radius ? 2 * (lo_c - radius) : 0;
    w.lo[row] = std::max(lo, previous_lo);
    w.hi[row] = std::min(columns - 1, 2 * hi_c + 1);
  }
  w.hi.back() = columns - 1;  // reached already unless radius is 0 and the column count odd
  return w;
}

DtwResult fastdtw(std::span<const double> x, std::span<const double> y, std::size_t radius,
                  const DtwOptions& options) {
  require_series(x, "FastDTW series x");
  require_series(y, "FastDTW series y");
  return refine(x, y, radius, options);
}

}  // namespace ballast::analysis
