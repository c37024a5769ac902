#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "ballast/analysis/compression_metrics.h"
#include "ballast/analysis/error.h"
#include "ballast/analysis/line_fit.h"
#include "ballast/analysis/relative_error.h"
#include "ballast/analysis/shear_metrics.h"
#include "ballast/analysis/statistics.h"
#include "synthetic.h"

namespace ballast::analysis {
namespace {

constexpr double kn_per_mm = 1e6;  // N/m
constexpr double deg = std::numbers::pi / 180;

TEST(AnalysisMetrics, BOfALineOfSlope300IsExactly300) {
  // A single loading ramp 0..30 kN with path = F / (300 kN/mm): B is the slope by definition.
  std::vector<double> f, p;
  for (int k = 0; k <= 300; ++k) f.push_back(100.0 * k), p.push_back(100.0 * k / (300 * kn_per_mm));
  const CompressionMetrics m = compression_metrics(f, p);
  EXPECT_NEAR(m.stiffness / kn_per_mm, 300.0, 1e-9);
  ASSERT_EQ(m.cycles.size(), 1u);
  EXPECT_NEAR(*m.branch_stiffness.at(0) / kn_per_mm, 300.0, 1e-9);
}

TEST(AnalysisMetrics, CyclesSettlementAndInitialPathOfAKnownProgramme) {
  // Analytic by construction (synthetic.h): B = 250 kN/mm, 0.015 mm between cycles (the paper's
  // order of magnitude), initial path 0.98 * 30 kN / B = 0.1176 mm.
  const auto prog = testing::compression_programme(250 * kn_per_mm, 0.015e-3,
                                                   [](int c, int l) { return std::size_t(3 + c + l); });
  const CompressionMetrics m = compression_metrics(prog.force, prog.path);
  ASSERT_EQ(m.cycles.size(), 4u);
  EXPECT_NEAR(m.stiffness / kn_per_mm, 250.0, 1e-6);
  for (const auto& b : m.branch_stiffness) EXPECT_NEAR(*b / kn_per_mm, 250.0, 1e-6);
  ASSERT_EQ(m.settlements.size(), 3u);
  for (const double s : m.settlements) EXPECT_NEAR(s, 0.015e-3, 1e-12);
  EXPECT_NEAR(m.initial_path, 0.98 * 30e3 / (250 * kn_per_mm), 1e-12);
  // Each cycle's loading branch starts at its trough (0 or 1 kN) and ends at 30 kN.
  for (const LoadingCycle& c : m.cycles) {
    EXPECT_LE(prog.force[c.trough], 1e3);
    EXPECT_EQ(prog.force[c.peak], 30e3);
  }
}

TEST(AnalysisMetrics, CommonSlopeRemovesOffsetsBetweenBranches) {
  // Two branches of slope 2 offset by 10: a single line through both would be far from 2.
  const std::vector<SampleGroup> groups{{{0, 1, 2}, {0, 2, 4}}, {{0.5, 1.5}, {11, 13}}};
  EXPECT_DOUBLE_EQ(common_slope(groups), 2.0);
  const LineFit fit = fit_line(std::vector<double>{0, 1, 2, 3}, std::vector<double>{1, 3, 5, 7});
  EXPECT_DOUBLE_EQ(fit.slope, 2.0);
  EXPECT_DOUBLE_EQ(fit.intercept, 1.0);
}

TEST(AnalysisMetrics, DilationAngleOfAnAnalyticCurve) {
  // Dilation: a contraction bowl up to 10 mm, then a straight line of slope tan(20 deg): the
  // window 15..25 mm sees only the line, so psi = 20 deg.
  std::vector<double> x, vertical;
  for (int k = 0; k <= 600; ++k) {
    const double s = 0.05e-3 * k;
    const double v = s < 10e-3 ? -0.2e-3 * (s / 10e-3) * (1 - s / 10e-3) : std::tan(20 * deg) * (s - 10e-3);
    x.push_back(s);
    vertical.push_back(-v + 3e-3);  // settlement positive, arbitrary offset
  }
  const std::vector<double> dilation = dilation_of(vertical);
  EXPECT_DOUBLE_EQ(dilation[0], 0.0);
  EXPECT_NEAR(dilation_angle(x, dilation) / deg, 20.0, 1e-9);
}

TEST(AnalysisMetrics, SecantFrictionAngleOfAnAnalyticCurve) {
  // Shear force Fn tan(55 deg) + 100 N sin(2 pi x / 1 mm) in the window: the median of a
  // symmetric oscillation over whole periods is its centre, so phi = 55 deg.
  const double fn = 20e3;
  std::vector<double> x, f;
  for (int k = 0; k <= 600; ++k) {
    x.push_back(0.05e-3 * k);
    f.push_back(x.back() < 15e-3 ? fn * x.back() / 15e-3
                                 : fn * std::tan(55 * deg) + 100 * std::sin(2 * std::numbers::pi * k / 20.0));
  }
  EXPECT_NEAR(secant_friction_angle(x, f, fn) / deg, 55.0, 1e-9);
}

TEST(AnalysisMetrics, RelativeErrorOfEquation1ByHand) {
  // a_exp = (1, 2, 2), a_sim = (1, 1, 4): (1a) = 0 + 1 + 4 = 5, (1b) = 1 + 4 + 4 = 9,
  // (1c) = sqrt(5 / 9).
  const std::vector<double> a{1, 2, 2}, b{1, 1, 4};
  EXPECT_DOUBLE_EQ(squared_difference_sum(a, b), 5.0);
  EXPECT_DOUBLE_EQ(squared_sum(a), 9.0);
  EXPECT_DOUBLE_EQ(relative_error(a, b), std::sqrt(5.0 / 9.0));
  EXPECT_DOUBLE_EQ(relative_error(a, a), 0.0);
}

TEST(AnalysisMetrics, MedianOfOddAndEvenCounts) {
  EXPECT_DOUBLE_EQ(median(std::vector<double>{3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{4, 1, 3, 2}), 2.5);
  EXPECT_EQ(pointwise_median({{1, 5}, {2, 6}, {9, 4}}), (std::vector<double>{2, 5}));
}

TEST(AnalysisMetrics, BadInputIsRejectedWithAClearMessage) {
  const std::vector<double> a{1, 2, 3}, shorter{1, 2}, nan{1, NAN, 3}, empty{};
  EXPECT_THROW(relative_error(a, shorter), AnalysisError);
  EXPECT_THROW(relative_error(a, nan), AnalysisError);
  EXPECT_THROW(relative_error(empty, empty), AnalysisError);
  EXPECT_THROW(relative_error(std::vector<double>{0, 0}, std::vector<double>{1, 1}), AnalysisError);
  EXPECT_THROW(median(empty), AnalysisError);
  EXPECT_THROW(pointwise_median({{1, 2}, {1}}), AnalysisError);
  EXPECT_THROW(fit_line(std::vector<double>{1, 1}, std::vector<double>{1, 2}), AnalysisError);
  // A test that stopped at 12 mm has no data in the 15..25 mm window.
  std::vector<double> x, v;
  for (int k = 0; k <= 120; ++k) x.push_back(0.1e-3 * k), v.push_back(0.0);
  try {
    dilation_angle(x, v);
    FAIL() << "empty window accepted";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("15.0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(secant_friction_angle(x, v, 10e3), AnalysisError);
  EXPECT_THROW(secant_friction_angle(x, v, 0), AnalysisError);
  // Force that never enters 15..25 kN: B is undefined.
  const std::vector<double> f{0, 5e3, 10e3, 5e3, 0}, p{0, 1e-5, 2e-5, 1e-5, 0};
  EXPECT_THROW(compression_metrics(f, p), AnalysisError);
  EXPECT_THROW(compression_metrics(std::vector<double>{1, 1, 1}, std::vector<double>{0, 0, 0}), AnalysisError);
}

}  // namespace
}  // namespace ballast::analysis
