#pragma once
// Independent, plain computations of the paper's characteristics straight from a recording, used to
// check the surrogate without the analysis module: B as the least-squares slope of force over path
// between 15 and 25 kN on the loading branches (Sect. 2.1), the settlement between cycles, psi from
// a line through the dilation curve between 15 and 25 mm, phi from the median shear force there
// (Sect. 4).
#include <vector>

#include "ballast/recording.h"

namespace ballast::data::testing {

// Loading branches: within each cycle (cycles separated by the force falling below half of the top
// force), the samples before the cycle's highest force.
std::vector<std::vector<std::size_t>> loading_branches(const Recording& r);
double loading_slope(const Recording& r, double f_lo, double f_hi);  // N/m, mean over the loading branches
double loading_slope(const Recording& r, const std::vector<std::size_t>& branch, double f_lo, double f_hi);
// Path where each loading branch first passes `force`, linearly interpolated.
std::vector<double> path_at_force(const Recording& r, double force);
double dilation_angle(const Recording& r, double x_lo, double x_hi);       // rad, upward positive
double friction_angle(const Recording& r, double x_lo, double x_hi);       // rad, nominal normal load
double friction_angle_of_median(const std::vector<Recording>& repeats, double x_lo, double x_hi);
double dilation_angle_of_median(const std::vector<Recording>& repeats, double x_lo, double x_hi);

double median(std::vector<double> v);

}  // namespace ballast::data::testing
