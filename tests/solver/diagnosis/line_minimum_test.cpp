// The diagnosis's refit minimiser on functions whose minima are known in closed form.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/line_minimum.h"
#include "ballast/analysis/error.h"

namespace ballast::analysis::diagnosis {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kLog4 = std::log(4.0);  // the diagnosis's grid: doublings squared

TEST(LineMinimum, FindsAParabolasVertexBeyondTheGridInAFewEvaluations) {
  // 100 (x - 3)^2: a chi-square that changes by 1 over 0.1 of x (the diagnosis's tolerances);
  // the vertex lies two spacings beyond the grid's end.
  int calls = 0;
  auto f = [&](double x) {
    ++calls;
    return 100 * (x - 3) * (x - 3);
  };
  const Minimum m = line_minimum(f, 0, 1, 1, -20, 20, {1.0, 0.1, 20});
  EXPECT_TRUE(m.converged);
  EXPECT_NEAR(m.x, 3, 0.1);
  EXPECT_LT(m.value, 1.0);
  EXPECT_EQ(m.evaluations, calls);
  EXPECT_LE(m.evaluations, 8);  // grid 3, walk 2 (2.6, 5.2), the vertex and two moves off it
  // Every evaluation is a sample, in increasing x, with its value; the minimum is among them.
  ASSERT_EQ(m.samples.size(), static_cast<std::size_t>(m.evaluations));
  for (std::size_t k = 0; k < m.samples.size(); ++k) {
    EXPECT_DOUBLE_EQ(m.samples[k].second, 100 * (m.samples[k].first - 3) * (m.samples[k].first - 3));
    if (k > 0) {
      EXPECT_LT(m.samples[k - 1].first, m.samples[k].first);
    }
  }
  EXPECT_NE(std::find(m.samples.begin(), m.samples.end(), std::pair{m.x, m.value}), m.samples.end());
}

TEST(LineMinimum, TheGridFindsTheDeeperOfTwoValleys) {
  // A shallow valley at -0.2 (value 5) beside the start, the deep one at 3 (value 0).
  auto f = [](double x) { return std::min((x + 0.2) * (x + 0.2) + 5, 4 * (x - 3) * (x - 3)); };
  const Minimum m = line_minimum(f, 0, kLog4, 2, -20, 20, {1e-3, 1e-3, 40});
  EXPECT_TRUE(m.converged);
  EXPECT_NEAR(m.x, 3, 0.02);
}

TEST(LineMinimum, NarrowsRoundAnInteriorGridPoint) {
  const Minimum m = line_minimum([](double x) { return (x + 1) * (x + 1); }, 0, kLog4, 2, -20, 20, {1e-6, 1e-3, 40});
  EXPECT_TRUE(m.converged);
  EXPECT_NEAR(m.x, -1, 1e-3);
}

TEST(LineMinimum, StopsAtTheBoundWhenTheMinimumLiesBeyondIt) {
  const Minimum m = line_minimum([](double x) { return (x - 10) * (x - 10); }, 0, 1, 1, -5, 5, {1e-6, 1e-2, 40});
  EXPECT_NEAR(m.x, 5, 1e-2);
  EXPECT_NEAR(m.value, 25, 0.2);
}

TEST(LineMinimum, TreatsInfiniteValuesAsWorse) {
  // As a refit whose simulations stop above x = 2.5: (x - 2)^2 below it, infinite above.
  int infinite = 0;
  auto f = [&](double x) {
    if (x > 2.5) {
      ++infinite;
      return kInf;
    }
    return (x - 2) * (x - 2);
  };
  const Minimum m = line_minimum(f, 2.2, 1, 1, -10, 10, {1e-4, 1e-2, 40});
  EXPECT_GT(infinite, 0);
  EXPECT_TRUE(m.converged);
  EXPECT_NEAR(m.x, 2, 1e-2);
}

TEST(LineMinimum, GivesUpAfterTheGridWhereEverythingIsInfinite) {
  const Minimum m = line_minimum([](double) { return kInf; }, 0, kLog4, 2, -10, 10, {1, 0.1, 40});
  EXPECT_FALSE(std::isfinite(m.value));
  EXPECT_FALSE(m.converged);
  EXPECT_EQ(m.evaluations, 5);
}

TEST(LineMinimum, StopsWhenTheValuesAgreeWithinTheTolerance) {
  // 0.01 (x - 0.2)^2 changes by less than 1 across the grid, whose best point is its middle:
  // nothing to gain beyond the scatter.
  const Minimum m = line_minimum([](double x) { return 0.01 * (x - 0.2) * (x - 0.2); }, 0, 1, 1, -10, 10, {1, 1e-6, 40});
  EXPECT_TRUE(m.converged);
  EXPECT_EQ(m.evaluations, 3);
}

TEST(LineMinimum, KeepsToItsBudget) {
  const Minimum m = line_minimum([](double x) { return -x; }, 0, 1, 1, -1e9, 1e9, {1e-12, 0, 6});
  EXPECT_EQ(m.evaluations, 6);
  EXPECT_FALSE(m.converged);
  EXPECT_GT(m.x, 5);
}

TEST(LineMinimum, RefusesABadSpacingReachOrInterval) {
  auto f = [](double x) { return x * x; };
  EXPECT_THROW(line_minimum(f, 0, 0, 1, -1, 1), AnalysisError);
  EXPECT_THROW(line_minimum(f, 0, 1, 0, -1, 1), AnalysisError);
  EXPECT_THROW(line_minimum(f, 0, 1, 1, 1, 1), AnalysisError);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
