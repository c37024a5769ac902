#pragma once
// The paper's Eq. 1: relative L2 error of a simulated curve against the measured one, both
// sampled at the same abscissae x = 0 .. x_end.
#include <span>

namespace ballast::analysis {

double squared_difference_sum(std::span<const double> a_exp, std::span<const double> a_sim);  // (1a)
double squared_sum(std::span<const double> a_exp);                                            // (1b)
// (1c) = sqrt((1a) / (1b)). Throws for unequal lengths, empty or non-finite input, or a
// measured curve that is zero everywhere.
double relative_error(std::span<const double> a_exp, std::span<const double> a_sim);

}  // namespace ballast::analysis
