#pragma once
// Least-squares straight lines y = intercept + slope x.
#include <cstddef>
#include <span>
#include <vector>

namespace ballast::analysis {

struct LineFit {
  double slope = 0;
  double intercept = 0;
  std::size_t samples = 0;
};

// Throws AnalysisError for fewer than two samples, unequal lengths or constant x.
LineFit fit_line(std::span<const double> x, std::span<const double> y);

// One slope shared by several groups, each with its own intercept (the least-squares slope of
// all groups' samples after removing each group's means). Used for B over several loading
// branches, which are offset from each other by the settlement between cycles.
struct SampleGroup {
  std::vector<double> x, y;
};
double common_slope(const std::vector<SampleGroup>& groups);

}  // namespace ballast::analysis
