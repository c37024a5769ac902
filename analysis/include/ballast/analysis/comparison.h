#pragma once
// Experiment against simulation with the paper's Eq. 1 (Sect. 4, Tables 2-4).
#include <cstddef>
#include <span>
#include <vector>

#include "ballast/analysis/time_shifted_median.h"

namespace ballast::analysis {

// Compression: the simulated force is aligned to the measured one (which is the reference) and
// the same map carries the simulated path onto the measured samples; Eq. 1 of the paths.
struct CompressionComparison {
  double path_error = 0;        // eps_rel(p_exp, p_sim)
  double dtw_distance = 0;      // of the force alignment, N
  std::vector<double> simulated_path;  // on the measured samples
};
CompressionComparison compare_compression(const ForcePathSeries& experiment, const ForcePathSeries& simulation,
                                          const TimeShiftOptions& options = {});

// Shear: both curves over shear path; the simulated one is interpolated at the measured
// abscissae from the start to x_end, the smaller of the two curves' ends.
struct ShearCurve {
  std::span<const double> shear_path, dilation, shear_force;
};
struct ShearComparison {
  double dilation_error = 0;     // eps_rel(v_exp, v_sim)
  double shear_force_error = 0;  // eps_rel(sf_exp, sf_sim)
  double x_end = 0;              // m
  std::size_t samples = 0;
};
ShearComparison compare_shear(const ShearCurve& experiment, const ShearCurve& simulation);

}  // namespace ballast::analysis
