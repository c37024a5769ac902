// The start fit's root finder (monotone_root.h) on functions whose roots are known in closed form.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/monotone_root.h"
#include "ballast/analysis/error.h"

namespace ballast::analysis::diagnosis {
namespace {

TEST(MonotoneRoot, AnExactSlopeGuessFindsALinearRootInOneStep) {
  const Root r = monotone_root([](double x) { return 2 * (x - 3); }, 0, 2, -10, 10, {1e-12, 8});
  EXPECT_TRUE(r.converged);
  EXPECT_DOUBLE_EQ(r.x, 3);
  EXPECT_EQ(r.evaluations, 2);
}

TEST(MonotoneRoot, TheSecantCorrectsAWrongExponentInOneMoreStep) {
  // log B = 0.42 log E + c, the tiny box's measured exponent (2026-12-18), against the Hertz guess
  // 2/3: the secant through two points of a line is the line.
  const double target = std::log(20e12);
  const auto g = [&](double x) { return 0.42 * (x - target); };
  const Root r = monotone_root(g, std::log(150e9), 2.0 / 3.0, std::log(1e9), std::log(1e14), {1e-9, 8});
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, target, 1e-9);
  EXPECT_EQ(r.evaluations, 3);
}

TEST(MonotoneRoot, TheIllinoisStepsCloseABracketOnACurvedFunction) {
  // x^3 - 2 from 0 with a poor slope guess: the first step overshoots to 4 and brackets the root.
  const Root r = monotone_root([](double x) { return x * x * x - 2; }, 0, 0.5, -10, 10, {1e-10, 40});
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, std::cbrt(2.0), 1e-10);
  EXPECT_LT(r.evaluations, 20);
  EXPECT_FALSE(r.at_bound);
}

TEST(MonotoneRoot, ARootBeyondTheRangeEndsAtTheBoundAndSaysSo) {
  std::vector<double> xs;
  const Root r = monotone_root([&](double x) { xs.push_back(x); return x - 10; }, 1, 1, 0, 5, {1e-6, 8});
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.at_bound);
  EXPECT_DOUBLE_EQ(r.x, 5);
  EXPECT_DOUBLE_EQ(r.value, -5);
  EXPECT_EQ(xs, (std::vector<double>{1, 5}));  // the bound is evaluated once, then the walk stops
}

TEST(MonotoneRoot, ASecantThatNoiseTurnedTheWrongWayIsReplacedByTheGuess) {
  // x - 3, but the sample at 1 came out below the one at 0 (chaos in a simulation): the secant
  // there points backwards, and the step keeps the guess's direction.
  std::vector<double> xs;
  const auto g = [&](double x) {
    xs.push_back(x);
    return x == 1 ? -3.5 : x - 3;
  };
  const Root r = monotone_root(g, 0, 3, -10, 10, {1e-9, 20});
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, 3, 1e-9);
  ASSERT_GE(xs.size(), 3u);
  EXPECT_DOUBLE_EQ(xs[1], 1);
  EXPECT_NEAR(xs[2], 1 + 3.5 / 3, 1e-12);
}

TEST(MonotoneRoot, TheBudgetEndsItWithTheBestPointSeen) {
  const Root r = monotone_root([](double x) { return x * x * x - 2; }, 0, 0.5, -10, 10, {1e-12, 2});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.evaluations, 2);
  EXPECT_DOUBLE_EQ(r.x, 0);  // |g(0)| = 2 beats |g(4)| = 62
  EXPECT_DOUBLE_EQ(r.value, -2);
}

TEST(MonotoneRoot, RefusesWhatItCannotSolve) {
  const auto g = [](double x) { return x; };
  EXPECT_THROW(monotone_root(g, 0, 1, 1, 1, {}), AnalysisError);
  EXPECT_THROW(monotone_root(g, 0, 0, -1, 1, {}), AnalysisError);
  EXPECT_THROW(monotone_root(g, 0, 1, -1, 1, {-1, 8}), AnalysisError);
  EXPECT_THROW(monotone_root(g, 0, 1, -1, 1, {0, 0}), AnalysisError);
  EXPECT_THROW(monotone_root([](double) { return std::nan(""); }, 0, 1, -1, 1, {}), AnalysisError);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
