#pragma once
// A root of a monotone function of one variable, for fits over simulations, where each evaluation
// is a set of DEM runs: a first step from a guessed slope, secants while the root is not yet
// bracketed, then the Illinois variant of regula falsi (Dowell & Jarratt, BIT 11, 1971), which
// keeps the bracket and, unlike plain regula falsi, does not stall at one of its ends. It stops
// once |g| is within the tolerance (for the start fit: the recordings' standard error), where the
// root lies beyond a bound, or after max_evaluations; it returns the point with the smallest |g|.
#include <functional>

namespace ballast::analysis::diagnosis {

struct RootSettings {
  double tolerance = 0;  // stop once |g| <= tolerance
  int max_evaluations = 8;
};

struct Root {
  double x = 0, value = 0;  // the point with the smallest |g| seen, and g there
  int evaluations = 0;
  bool converged = false;  // |value| <= tolerance
  bool at_bound = false;   // g does not change sign on the way to lo or hi: the root lies beyond it
};

// slope_guess: dg/dx expected at x0 (its sign is the function's direction; a secant that noise has
// turned the other way is replaced by it). Throws AnalysisError for an empty interval, a zero or
// non-finite slope guess, a negative tolerance, no evaluations, or a g that is not finite.
Root monotone_root(const std::function<double(double)>& g, double x0, double slope_guess, double lo, double hi,
                   const RootSettings& settings);

}  // namespace ballast::analysis::diagnosis
