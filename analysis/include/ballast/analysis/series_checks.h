#pragma once
// Input checks shared by every analysis function. Each throws AnalysisError whose message names
// the series (`what`) and the first offending sample.
#include <cstddef>
#include <span>
#include <string_view>

namespace ballast::analysis {

// Non-empty and every sample finite (no NaN, no infinity).
void require_series(std::span<const double> values, std::string_view what);

// Both pass require_series and have the same number of samples.
void require_paired(std::span<const double> a, std::string_view what_a, std::span<const double> b,
                    std::string_view what_b);

}  // namespace ballast::analysis
