#pragma once
// The cells of the cost matrix a warping path may visit. Row i (sample i of the first series)
// admits the columns lo[i]..hi[i] (samples of the second series, inclusive). Both bounds never
// decrease from row to row: that shape is what lets the DTW sweep anti-diagonals with working
// memory linear in the number of rows, and what FastDTW's projected windows and Sakoe-Chiba
// bands have in common.
#include <cstddef>
#include <vector>

namespace ballast::analysis {

struct WarpingWindow {
  std::size_t columns = 0;
  std::vector<std::size_t> lo, hi;

  std::size_t rows() const { return lo.size(); }
  std::size_t cells() const;
};

// Every cell: exact DTW.
WarpingWindow full_window(std::size_t rows, std::size_t columns);

// Sakoe-Chiba band of `radius` columns around the straight line from (0, 0) to
// (rows-1, columns-1); for equal lengths this is |i - j| <= radius. For unequal lengths a
// radius narrower than the slope leaves no path, which dtw() reports.
WarpingWindow sakoe_chiba_window(std::size_t rows, std::size_t columns, std::size_t radius);

// Throws AnalysisError ("window admits no path ...") unless the window starts at (0, 0), ends at
// (rows-1, columns-1), its bounds never decrease and consecutive rows overlap or touch, which
// together are exactly the condition for a monotone, connected path to exist inside it.
void require_path_exists(const WarpingWindow& window);

}  // namespace ballast::analysis
