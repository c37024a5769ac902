#include "ballast/analysis/warping_window.h"

#include <algorithm>
#include <string>

#include "ballast/analysis/error.h"

namespace ballast::analysis {

std::size_t WarpingWindow::cells() const {
  std::size_t total = 0;
  for (std::size_t i = 0; i < rows(); ++i) total += hi[i] - lo[i] + 1;
  return total;
}

WarpingWindow full_window(std::size_t rows, std::size_t columns) {
  if (rows == 0 || columns == 0) throw AnalysisError("warping window of an empty series");
  return WarpingWindow{columns, std::vector<std::size_t>(rows, 0), std::vector<std::size_t>(rows, columns - 1)};
}

WarpingWindow sakoe_chiba_window(std::size_t rows, std::size_t columns, std::size_t radius) {
  WarpingWindow w = full_window(rows, columns);
  if (rows == 1) return w;  // the line from (0,0) to (0,m-1) is the row itself
  for (std::size_t i = 0; i < rows; ++i) {
    // Rounded centre of the diagonal line, in integers so that bounds are exactly monotone.
    const std::size_t centre = (2 * i * (columns - 1) + (rows - 1)) / (2 * (rows - 1));
    w.lo[i] = centre > radius ? centre - radius : 0;
    w.hi[i] = std::min(columns - 1, centre + radius);
  }
  return w;
}

void require_path_exists(const WarpingWindow& w) {
  const auto fail = [](const std::string& why) {
    throw AnalysisError("warping window admits no path: " + why);
  };
  if (w.rows() == 0 || w.columns == 0) fail("it has no cells");
  if (w.hi.size() != w.rows()) fail("lo and hi have different numbers of rows");
  if (w.lo.front() != 0) fail("row 0 does not start at column 0");
  if (w.hi.back() != w.columns - 1)
    fail("the last row ends at column " + std::to_string(w.hi.back()) + ", not at the last column " +
         std::to_string(w.columns - 1));
  for (std::size_t i = 0; i < w.rows(); ++i) {
    const std::string row = "row " + std::to_string(i);
    if (w.lo[i] > w.hi[i] || w.hi[i] >= w.columns) fail(row + " has no valid columns");
    if (i == 0) continue;
    if (w.lo[i] < w.lo[i - 1] || w.hi[i] < w.hi[i - 1]) fail(row + " has bounds below the previous row's");
    if (w.lo[i] > w.hi[i - 1] + 1)
      fail(row + " starts at column " + std::to_string(w.lo[i]) + " but row " + std::to_string(i - 1) +
           " ends at column " + std::to_string(w.hi[i - 1]) +
           " (a band narrower than the slope between the series' lengths?)");
  }
}

}  // namespace ballast::analysis
