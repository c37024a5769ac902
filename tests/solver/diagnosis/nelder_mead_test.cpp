#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/nelder_mead.h"

namespace ballast::analysis::diagnosis {
namespace {

TEST(DiagnosisNelderMead, FindsTheMinimumOfAQuadratic) {
  // (x - 3)^2 + 10 (y + 1)^2 has its minimum 0 at (3, -1).
  auto f = [](const std::vector<double>& x) { return (x[0] - 3) * (x[0] - 3) + 10 * (x[1] + 1) * (x[1] + 1); };
  const Minimum m = nelder_mead(f, {0, 0}, {1, 1}, {1e-10, 1e-4, 500});
  EXPECT_TRUE(m.converged);
  EXPECT_NEAR(m.x[0], 3, 1e-3);
  EXPECT_NEAR(m.x[1], -1, 1e-3);
}

TEST(DiagnosisNelderMead, StopsWithinTheBudget) {
  auto f = [](const std::vector<double>& x) { return (x[0] - 30) * (x[0] - 30); };
  const Minimum m = nelder_mead(f, {0}, {1}, {1e-12, 0, 6});
  EXPECT_LE(m.evaluations, 6 + 2);  // a step may take two evaluations past the check
  EXPECT_FALSE(m.converged);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
