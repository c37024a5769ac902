#pragma once
// Derivative-free minimisation over a few coordinates, one line minimum (line_minimum.h) along each
// in turn, sweep after sweep: Powell's method without its direction updates, since the coordinates
// are physical parameters with ranges of their own and every evaluation is a set of simulations.
// A sweep that gains no more than the line settings' tolerance (for the diagnosis: a chi-square of
// 1, the scatter) ends it. Values are remembered, so the point each line starts from costs nothing.
#include <functional>
#include <vector>

#include "ballast/analysis/diagnosis/line_minimum.h"

namespace ballast::analysis::diagnosis {

struct Coordinate {
  double x0 = 0;       // where it starts
  double spacing = 0;  // of the line's first look either side
  double lo = 0, hi = 0;
};

struct DescentSettings {
  MinimiseSettings line{1.0, 0.1, 8};
  int max_sweeps = 2;
};

struct DescentMinimum {
  std::vector<double> x;
  double value = 0;
  int evaluations = 0;  // distinct points
  int sweeps = 0;
  bool converged = false;  // the last sweep gained no more than the tolerance (also: nothing was finite)
};

// Throws AnalysisError for no coordinates or a coordinate line_minimum refuses.
DescentMinimum coordinate_descent(const std::function<double(const std::vector<double>&)>& f,
                                  const std::vector<Coordinate>& coordinates, const DescentSettings& settings = {});

}  // namespace ballast::analysis::diagnosis
