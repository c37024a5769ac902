#pragma once
// Recording against simulation, feature by feature, in units of the recordings' own scatter.
//
// For each feature both sides have repeats. `in_scatter` is the difference of the means divided by
// the recordings' repeat-to-repeat standard deviation (the unit the issue asks for: "3.8 x scatter").
// Whether a difference is a finding is judged on `t`, the same difference over its standard error
// sqrt(s_rec^2/n_rec + s_sim^2/n_sim): with two or three repeats a side, a difference of one scatter
// is often chance. Standard deviations are floored at floor_fraction of the recordings' mean, so that
// repeats that happen to agree closely do not turn any difference into a finding.
#include <cstddef>
#include <string>
#include <vector>

#include "ballast/analysis/diagnosis/features.h"

namespace ballast::analysis::diagnosis {

struct Residual {
  std::string key;
  double measured = 0, simulated = 0;  // means, SI
  double scatter = 0;                  // recordings' repeat standard deviation (floored), SI
  double standard_error = 0;           // of the difference, SI
  double in_scatter = 0;               // (measured - simulated) / scatter
  double t = 0;                        // (measured - simulated) / standard_error
};

struct ResidualSettings {
  double floor_fraction = 0.02;  // of |measured mean|
};

// Mean and sample standard deviation (n - 1) of repeats; sd is NaN for fewer than two.
struct Moments {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
Moments moments(const std::vector<double>& v);

// Features present on both sides with at least two repeats each, in key order.
std::vector<Residual> residuals(const FeatureTable& measured, const FeatureTable& simulated,
                                const ResidualSettings& settings = {});

// sum of t^2: how far the simulation is from the recordings as a whole.
double chi_square(const std::vector<Residual>& r);

// sum over the reference's features of ((measured mean - simulated mean) / the reference's standard
// error)^2: a refit's objective, whose weights must not move with the parameter (with the
// simulation's own spread in them, a compliance that made two seeds' slopes agree more closely
// raised t, and the chi-square, on its way to the planted value). A feature the simulation lacks
// counts as in the reference.
double chi_square_with_weights_of(const std::vector<Residual>& reference, const FeatureTable& simulated);

}  // namespace ballast::analysis::diagnosis
