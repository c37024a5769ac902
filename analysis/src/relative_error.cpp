#include "ballast/analysis/relative_error.h"

#include <cmath>

#include "ballast/analysis/error.h"
#include "ballast/analysis/series_checks.h"

namespace ballast::analysis {

double squared_difference_sum(std::span<const double> a_exp, std::span<const double> a_sim) {
  require_paired(a_exp, "measured curve", a_sim, "simulated curve");
  double sum = 0;
  for (std::size_t k = 0; k < a_exp.size(); ++k) sum += (a_exp[k] - a_sim[k]) * (a_exp[k] - a_sim[k]);
  return sum;
}

double squared_sum(std::span<const double> a_exp) {
  require_series(a_exp, "measured curve");
  double sum = 0;
  for (const double a : a_exp) sum += a * a;
  return sum;
}

double relative_error(std::span<const double> a_exp, std::span<const double> a_sim) {
  const double diff = squared_difference_sum(a_exp, a_sim);
  const double norm = squared_sum(a_exp);
  if (norm == 0) throw AnalysisError("relative error: the measured curve is zero everywhere (Eq. 1b is 0)");
  return std::sqrt(diff / norm);
}

}  // namespace ballast::analysis
