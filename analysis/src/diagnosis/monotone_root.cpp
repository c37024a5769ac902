#include "ballast/analysis/diagnosis/monotone_root.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ballast/analysis/error.h"

namespace ballast::analysis::diagnosis {

Root monotone_root(const std::function<double(double)>& g, double x0, double slope_guess, double lo, double hi,
                   const RootSettings& settings) {
  if (!(lo < hi)) throw AnalysisError("monotone_root: empty interval [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  if (!(slope_guess != 0) || !std::isfinite(slope_guess))
    throw AnalysisError("monotone_root: the slope guess must be finite and non-zero, not " + std::to_string(slope_guess));
  if (!(settings.tolerance >= 0)) throw AnalysisError("monotone_root: the tolerance must be >= 0");
  if (settings.max_evaluations < 1) throw AnalysisError("monotone_root: at least one evaluation is needed");
  Root out;
  auto at = [&](double x) {
    const double v = g(x);
    if (!std::isfinite(v)) throw AnalysisError("monotone_root: g(" + std::to_string(x) + ") is not finite");
    if (out.evaluations == 0 || std::abs(v) < std::abs(out.value)) {
      out.x = x;
      out.value = v;
    }
    ++out.evaluations;
    return v;
  };
  const auto done = [&] { return std::abs(out.value) <= settings.tolerance || out.evaluations >= settings.max_evaluations; };
  const auto opposite = [](double a, double b) { return (a < 0) != (b < 0); };

  double xa = std::clamp(x0, lo, hi), ga = at(xa);
  double xb = xa, gb = ga;
  bool bracketed = false;
  while (!done()) {
    double next;
    if (bracketed) {
      next = xb - gb * (xb - xa) / (gb - ga);
    } else {
      double slope = xb == xa ? slope_guess : (gb - ga) / (xb - xa);
      if (!(slope * slope_guess > 0)) slope = slope_guess;
      next = std::clamp(xb - gb / slope, lo, hi);
      if (next == xb) {
        out.at_bound = true;
        break;
      }
    }
    const double gn = at(next);
    if (bracketed) {
      if (opposite(gn, gb)) {
        xa = xb;
        ga = gb;
      } else {
        ga *= 0.5;  // Illinois: the end that stays has its value halved
      }
    } else {
      bracketed = opposite(gn, gb);
      xa = xb;
      ga = gb;
    }
    xb = next;
    gb = gn;
  }
  out.converged = std::abs(out.value) <= settings.tolerance;
  return out;
}

}  // namespace ballast::analysis::diagnosis
