#include "ballast/analysis/series_checks.h"

#include <cmath>
#include <string>

#include "ballast/analysis/error.h"

namespace ballast::analysis {

void require_series(std::span<const double> values, std::string_view what) {
  if (values.empty()) throw AnalysisError(std::string(what) + " is empty (expected at least one sample)");
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      throw AnalysisError(std::string(what) + " has a non-finite value (" + std::to_string(values[k]) +
                          ") at sample " + std::to_string(k) + " (expected finite numbers)");
}

void require_paired(std::span<const double> a, std::string_view what_a, std::span<const double> b,
                    std::string_view what_b) {
  require_series(a, what_a);
  require_series(b, what_b);
  if (a.size() != b.size())
    throw AnalysisError(std::string(what_a) + " has " + std::to_string(a.size()) + " samples but " +
                        std::string(what_b) + " has " + std::to_string(b.size()) +
                        " (expected equal lengths)");
}

}  // namespace ballast::analysis
