#include "ballast/analysis/time_shifted_median.h"

#include <limits>
#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/series_checks.h"
#include "ballast/analysis/statistics.h"

namespace ballast::analysis {
namespace {

void require_test(const ForcePathSeries& t, std::size_t index) {
  const std::string name = "test " + std::to_string(index);
  require_paired(t.force, name + " normal force", t.path, name + " vertical path");
  require_paired(t.force, name + " normal force", t.time, name + " time");
}

std::vector<double> zeroed(std::span<const double> path, bool zero) {
  std::vector<double> out(path.begin(), path.end());
  if (zero)
    for (double& p : out) p -= path[0];
  return out;
}

}  // namespace

AlignedTest align_to_reference(const ForcePathSeries& test, std::span<const double> reference_force,
                               const TimeShiftOptions& options) {
  const DtwResult r = align(test.force, reference_force, options.method);
  const ReferenceMap map = reference_map(r.path, reference_force.size());
  const std::vector<double> path = zeroed(test.path, options.zero_paths);
  return {warp_to_reference(test.force, map, options.run_value), warp_to_reference(path, map, options.run_value),
          r.distance};
}

TimeShiftedMedian time_shifted_median(const std::vector<ForcePathSeries>& tests, std::size_t reference,
                                      const TimeShiftOptions& options) {
  if (tests.empty()) throw AnalysisError("time-shifted median of no tests");
  if (reference >= tests.size())
    throw AnalysisError("reference test " + std::to_string(reference) + " out of range (" +
                        std::to_string(tests.size()) + " tests)");
  for (std::size_t k = 0; k < tests.size(); ++k) require_test(tests[k], k);
  const ForcePathSeries& ref = tests[reference];

  TimeShiftedMedian out;
  out.reference = reference;
  out.time.assign(ref.time.begin(), ref.time.end());
  std::vector<std::vector<double>> forces, paths;
  for (std::size_t k = 0; k < tests.size(); ++k) {
    AlignedTest a = k == reference
                        ? AlignedTest{{ref.force.begin(), ref.force.end()}, zeroed(ref.path, options.zero_paths), 0.0}
                        : align_to_reference(tests[k], ref.force, options);
    forces.push_back(a.force);
    paths.push_back(a.path);
    out.aligned.push_back(std::move(a));
  }
  out.force = pointwise_median(forces);
  out.path = pointwise_median(paths);
  return out;
}

std::size_t medoid_reference(const std::vector<ForcePathSeries>& tests, const AlignmentMethod& method) {
  if (tests.empty()) throw AnalysisError("reference choice among no tests");
  for (std::size_t k = 0; k < tests.size(); ++k) require_test(tests[k], k);
  std::vector<double> total(tests.size(), 0.0);
  for (std::size_t a = 0; a < tests.size(); ++a)
    for (std::size_t b = a + 1; b < tests.size(); ++b) {
      const double d = align(tests[a].force, tests[b].force, method).distance;
      total[a] += d;
      total[b] += d;
    }
  std::size_t best = 0;
  for (std::size_t k = 1; k < tests.size(); ++k)
    if (total[k] < total[best]) best = k;
  return best;
}

}  // namespace ballast::analysis
