#pragma once
// Medians as the paper takes them: of a set of values, and pointwise over equal-length series.
#include <span>
#include <vector>

namespace ballast::analysis {

// Median (mean of the two middle values for an even count). Throws for no or non-finite values.
double median(std::span<const double> values);

// Sample-by-sample median of series that all have the same length.
std::vector<double> pointwise_median(const std::vector<std::vector<double>>& series);

}  // namespace ballast::analysis
