#pragma once
// Derivative-free minimisation (Nelder & Mead 1965, standard coefficients 1, 2, 1/2, 1/2) for refits
// over simulations, where each evaluation is a set of DEM runs: so it stops as soon as the simplex's
// function values agree within `tolerance` (for the diagnosis: a chi-square of 1, i.e. the scatter)
// and its vertices within x_tolerance of each other, or after max_evaluations.
#include <functional>
#include <vector>

namespace ballast::analysis::diagnosis {

struct MinimiseSettings {
  double tolerance = 1.0;         // stop when max f - min f over the simplex is below this ...
  double x_tolerance = 0.0;       // ... and no vertex is farther than this from the best (per coordinate)
  int max_evaluations = 20;
};

struct Minimum {
  std::vector<double> x;
  double value = 0;
  int evaluations = 0;
  bool converged = false;         // by tolerance, not by the evaluation budget
};

// step: the initial simplex's offset along each coordinate. Throws AnalysisError for an empty x0 or
// a step of another size.
Minimum nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                    const std::vector<double>& step, const MinimiseSettings& settings = {});

}  // namespace ballast::analysis::diagnosis
