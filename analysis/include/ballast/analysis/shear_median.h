#pragma once
// The median of direct shear tests under one normal load (paper Sect. 2.2 and 4: "the median is
// applied directly"): every test on a common shear-path grid, then the pointwise median.
#include <span>
#include <vector>

namespace ballast::analysis {

struct ShearSeries {
  std::span<const double> shear_path;     // m
  std::span<const double> shear_force;    // N
  std::span<const double> vertical_path;  // m, settlement positive
  std::span<const double> normal_force;   // N; may be empty
};

struct ShearMedianOptions {
  double step = 1e-4;         // m, grid spacing (0.1 mm)
  bool zero_at_start = true;  // measure shear and vertical path from each test's first sample
};

struct ShearMedian {
  std::vector<double> shear_path, shear_force, vertical_path, normal_force;  // normal_force empty
                                                                              // unless all tests have it
  std::vector<double> contributors;  // tests covering each grid point
};

ShearMedian shear_median(const std::vector<ShearSeries>& tests, const ShearMedianOptions& options = {});

}  // namespace ballast::analysis
