#pragma once
// The time-shifted median of compression tests (paper Sect. 2.1, Fig. 5a):
//   1. choose one test's normal force as the reference;
//   2. align every other test's normal force to it by DTW, giving an index map onto the
//      reference's samples, and take the pointwise median of the forces;
//   3. carry the *same* map to that test's vertical path and take the pointwise median;
//   4. the two medians over the reference's time form the median force-path curve.
#include <cstddef>
#include <span>
#include <vector>

#include "ballast/analysis/alignment.h"

namespace ballast::analysis {

struct ForcePathSeries {
  std::span<const double> time;   // s
  std::span<const double> force;  // N
  std::span<const double> path;   // m
};

struct TimeShiftOptions {
  AlignmentMethod method;
  RunValue run_value = RunValue::mean;
  bool zero_paths = true;  // subtract each test's first vertical path sample before the median
};

struct AlignedTest {
  std::vector<double> force, path;  // on the reference's samples
  double dtw_distance = 0;          // 0 for the reference itself
};

struct TimeShiftedMedian {
  std::size_t reference = 0;
  std::vector<double> time, force, path;
  std::vector<AlignedTest> aligned;  // one per input, in input order
};

// Throws AnalysisError for fewer than one test, a reference out of range or bad series.
TimeShiftedMedian time_shifted_median(const std::vector<ForcePathSeries>& tests, std::size_t reference,
                                      const TimeShiftOptions& options = {});

// One test carried onto a reference's samples: its force aligned to reference_force, the map
// applied to its force and path.
AlignedTest align_to_reference(const ForcePathSeries& test, std::span<const double> reference_force,
                               const TimeShiftOptions& options);

// The test whose normal force has the smallest summed DTW distance to all others (a medoid): a
// reference choice that does not depend on input order.
std::size_t medoid_reference(const std::vector<ForcePathSeries>& tests, const AlignmentMethod& method);

}  // namespace ballast::analysis
