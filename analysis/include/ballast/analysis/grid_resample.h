#pragma once
// Series over a monotone abscissa (shear path) put on the uniform grid x_q = q * step, so that
// tests can be compared point by point.
#include <cstddef>
#include <span>
#include <vector>

namespace ballast::analysis {

// Values on grid points first .. first + values.size() - 1.
struct GridSeries {
  std::size_t first = 0;
  std::vector<double> values;
  std::size_t end() const { return first + values.size(); }
};

// Linear interpolation of y(x) at every grid point within the range of x. Only samples where x
// exceeds all earlier samples are used: a measured shear path that jitters backwards does not
// fold the curve. Throws for bad input or when no grid point lies in the range.
GridSeries resample_on_grid(std::span<const double> x, std::span<const double> y, double step);

// Median, grid point by grid point, of the series that cover it (tests stopped early contribute
// where they have data); `contributors` counts them. Throws when a grid point inside the union
// is covered by none.
struct GridMedian {
  GridSeries median;
  std::vector<double> contributors;
};
GridMedian grid_median(const std::vector<GridSeries>& series);

}  // namespace ballast::analysis
