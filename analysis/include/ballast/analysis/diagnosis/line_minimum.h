#pragma once
// Derivative-free minimisation along one coordinate, for refits over simulations, where each
// evaluation is a set of DEM runs and so costs minutes:
//   1. look: a coarse grid x0 + j spacing, j = -reach ... reach, since a chi-square over a
//      mechanism's strength can have more than one valley (measured: a frame compliance a fifth of
//      the one planted fitted worse than none at all); where the grid's best is at its end, walk on
//      outwards with steps that grow by the golden ratio (Press et al., Numerical Recipes, mnbrak)
//      until f rises again or a bound is reached;
//   2. narrow the bracket round the best by parabolic interpolation through its three points
//      (Brent 1973), with a golden-section step where the parabola is unreliable.
// It stops as soon as the bracket's function values agree within `tolerance` of the best (for the
// diagnosis: a chi-square of 1, the scatter: what is left to gain lies inside it) or the bracket
// has narrowed to x_tolerance either side of the best, or after max_evaluations. An infinite or NaN
// value (a simulation that stopped) counts as higher than any other.
#include <functional>
#include <utility>
#include <vector>

namespace ballast::analysis::diagnosis {

struct MinimiseSettings {
  double tolerance = 1.0;    // stop when the bracket's values lie within this of the best, ...
  double x_tolerance = 0.0;  // ... or its ends within this of the best point
  int max_evaluations = 20;
};

struct Minimum {
  double x = 0;
  double value = 0;
  int evaluations = 0;
  bool converged = false;  // by the tolerances, not by the budget
  // Every point evaluated, in increasing x (a point clamped onto a bound once): where the search
  // looked and what it found, so that a user can see the valley and the noise on its floor.
  std::vector<std::pair<double, double>> samples;
};

// Minimum of f over [lo, hi] (the grid is clamped into it). Throws AnalysisError for a spacing
// that is not positive, a reach below 1 or an empty interval.
Minimum line_minimum(const std::function<double(double)>& f, double x0, double spacing, int reach, double lo,
                     double hi, const MinimiseSettings& settings = {});

// The first look's points, x0 + j spacing for j = -reach ... reach clamped into [lo, hi] (repeats
// left in), which line_minimum evaluates whatever they give: a caller whose evaluations are
// simulations can run them as one batch beforehand.
std::vector<double> line_grid(double x0, double spacing, int reach, double lo, double hi);

}  // namespace ballast::analysis::diagnosis
