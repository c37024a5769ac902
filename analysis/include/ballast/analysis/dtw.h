#pragma once
// Dynamic time warping of two scalar series x (rows, index i) and y (columns, index j).
//
// The accumulated cost is D(i,j) = min(D(i-1,j) + d, D(i,j-1) + d, D(i-1,j-1) + w d) with
// d = cost(x[i], y[j]), D(0,0) = d(0,0), and w = 1 (symmetric1) or 2 (symmetric2). Ties are
// broken in that order (first x alone, then y alone, then both), which is the order of the
// python `fastdtw` package, so paths agree with it cell for cell.
//
// Implementation: an anti-diagonal sweep (cells of one anti-diagonal are independent, so the
// inner loop vectorises) over a WarpingWindow. Working memory for costs is three rows of the
// window's height; the path is recovered from step decisions stored at 2 bits per window cell
// (1 MB for an exact 2000 x 2000 alignment). dtw_distance() stores no decisions at all.
#include <cstddef>
#include <span>
#include <vector>

#include "ballast/analysis/warping_window.h"

namespace ballast::analysis {

enum class LocalCost { absolute, squared };        // |x - y| (fastdtw's default), (x - y)^2
enum class StepPattern { symmetric1, symmetric2 };  // diagonal step weight 1 or 2

struct DtwOptions {
  LocalCost cost = LocalCost::absolute;
  StepPattern step = StepPattern::symmetric1;
};

struct PathPoint {
  std::size_t i = 0;  // sample of x
  std::size_t j = 0;  // sample of y
  bool operator==(const PathPoint&) const = default;
};
using WarpingPath = std::vector<PathPoint>;  // from (0, 0) to (n-1, m-1), monotone, connected

struct DtwResult {
  double distance = 0;
  WarpingPath path;
};

// Exact DTW. Throws AnalysisError for an empty series or a non-finite sample.
DtwResult dtw(std::span<const double> x, std::span<const double> y, const DtwOptions& options = {});

// DTW restricted to `window` (rows = x.size(), columns = y.size()); also throws when the window
// admits no path.
DtwResult dtw(std::span<const double> x, std::span<const double> y, const WarpingWindow& window,
              const DtwOptions& options = {});

// The same distances without the path: memory linear in the window's height.
double dtw_distance(std::span<const double> x, std::span<const double> y,
                    const DtwOptions& options = {});
double dtw_distance(std::span<const double> x, std::span<const double> y,
                    const WarpingWindow& window, const DtwOptions& options = {});

// FastDTW (Salvador & Chan 2007) as the python `fastdtw` package computes it: halve both
// series (means of pairs, an odd last sample dropped) until one is shorter than radius + 2,
// align exactly there, then at each finer level run DTW inside the coarse path widened by
// `radius` cells and projected. Equals exact DTW when radius >= max(n, m). For radius 0 with an
// odd length, where the package fails, the projected window is extended to the matrix corner.
DtwResult fastdtw(std::span<const double> x, std::span<const double> y, std::size_t radius = 1,
                  const DtwOptions& options = {});

// The window FastDTW searches at one level: the coarse path (of the halved series) widened by
// `radius` coarse cells, each coarse cell covering 2 x 2 fine cells.
WarpingWindow project_window(const WarpingPath& coarse_path, std::size_t rows, std::size_t columns,
                             std::size_t radius);

}  // namespace ballast::analysis
