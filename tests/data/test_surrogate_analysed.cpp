// Acceptance (issue 4): the surrogate set, analysed with the project's own post-processing
// (analysis/: loading cycles, B, DTW time-shifted median, shear median, psi, phi), reproduces the
// published medians and ranges. Expected numbers: data/surrogate-targets.json, i.e. the paper's
// Sect. 2.1 (B ranges, settlement), Table 2 (B), Table 3 (psi) and Table 4 (phi), "exp" columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ballast/analysis/compression_metrics.h"
#include "ballast/analysis/recording_analysis.h"
#include "ballast/analysis/shear_metrics.h"
#include "direct_metrics.h"
#include "surrogate_fixture.h"

namespace ballast::data::testing {
namespace {

namespace an = ballast::analysis;
constexpr double kN = 1e3, mm = 1e-3;
double deg(double rad) { return rad * 180 / std::numbers::pi; }

const BallastTargets& targets_of(const std::string& ballast) {
  for (const auto& b : paper_surrogate_set().request.targets.ballasts)
    if (b.name == ballast) return b;
  throw std::runtime_error("no targets for " + ballast);
}

std::vector<an::ForcePathSeries> compression_series(const std::string& ballast) {
  std::vector<an::ForcePathSeries> out;
  for (const Recording* r : paper_surrogate_set().select(ballast, TestKind::compression))
    out.push_back(an::force_path_of(*r, ballast + " compression " + std::to_string(r->meta.repeat)));
  return out;
}

class DataSurrogateAnalysed : public ::testing::TestWithParam<std::string> {};

TEST_P(DataSurrogateAnalysed, PerTestSlopesSpanThePublishedRange) {
  const BallastTargets& t = targets_of(GetParam());
  std::vector<double> b;
  for (const auto& s : compression_series(GetParam())) b.push_back(an::compression_metrics(s.force, s.path).stiffness);
  std::sort(b.begin(), b.end());
  // Sect. 2.1: Calcite 273-559 kN/mm, Kieselkalk 230-287 kN/mm; 3 % for noise and manual levels.
  EXPECT_NEAR(b.front(), t.b_min, 0.03 * t.b_min);
  EXPECT_NEAR(b.back(), t.b_max, 0.03 * t.b_max);
  EXPECT_NEAR(median(b), t.b_median, 0.03 * t.b_median);
}

TEST_P(DataSurrogateAnalysed, TimeShiftedMedianHasThePublishedSlopeAndSettlement) {
  const BallastTargets& t = targets_of(GetParam());
  const auto tests = compression_series(GetParam());
  const an::TimeShiftOptions options;
  const an::TimeShiftedMedian m = an::time_shifted_median(tests, an::medoid_reference(tests, options.method), options);
  const an::CompressionMetrics metrics = an::compression_metrics(m.force, m.path);
  // Table 2 "exp B": 346 (Calcite), 272 (Kieselkalk) kN/mm, from the DTW median curve; 5 %.
  EXPECT_NEAR(metrics.stiffness, t.b_median, 0.05 * t.b_median);
  // Sect. 2.1: settlement between loading cycles "about 0.015 mm"; 20 %.
  ASSERT_FALSE(metrics.settlements.empty());
  EXPECT_NEAR(median(metrics.settlements), t.settlement_per_cycle, 0.2 * t.settlement_per_cycle);
  // Initial path below 1 mm (Sect. 2.1).
  EXPECT_LT(metrics.initial_path, 1 * mm);
}

TEST_P(DataSurrogateAnalysed, PlainPointwiseMedianDoesNotGiveTheCurve) {
  // Sect. 2.1: the manual timing makes a median over equal sample indices meaningless. With the
  // same medoid reference, the pointwise median force departs from the DTW median force by more
  // than the load-level step (5 kN) somewhere in every late cycle, while the DTW median follows it.
  const auto tests = compression_series(GetParam());
  const an::TimeShiftOptions options;
  const std::size_t ref = an::medoid_reference(tests, options.method);
  const an::TimeShiftedMedian dtw = an::time_shifted_median(tests, ref, options);
  std::size_t n = tests[ref].force.size();
  for (const auto& s : tests) n = std::min(n, s.force.size());
  double worst_pointwise = 0, worst_dtw = 0;
  for (std::size_t i = n / 2; i < n; ++i) {
    std::vector<double> f;
    for (const auto& s : tests) f.push_back(s.force[i]);
    worst_pointwise = std::max(worst_pointwise, std::abs(median(f) - tests[ref].force[i]));
    worst_dtw = std::max(worst_dtw, std::abs(dtw.force[i] - tests[ref].force[i]));
  }
  EXPECT_GT(worst_pointwise, 5 * kN);
  EXPECT_LT(worst_dtw, worst_pointwise / 2);
}

TEST_P(DataSurrogateAnalysed, ShearMediansHaveThePublishedAngles) {
  const BallastTargets& t = targets_of(GetParam());
  for (double load : {10 * kN, 20 * kN, 30 * kN}) {
    std::vector<Recording> group;
    std::vector<an::ShearSeries> series;
    for (const Recording* r : paper_surrogate_set().select(GetParam(), TestKind::shear, load)) group.push_back(*r);
    for (const Recording& r : group) series.push_back(an::shear_series_of(r, GetParam() + " shear"));
    const an::ShearMedian m = an::shear_median(series);
    const double psi = an::dilation_angle(m.shear_path, an::dilation_of(m.vertical_path));
    const double phi = an::secant_friction_angle(m.shear_path, m.shear_force, load);
    // Table 3 and Table 4 "exp" columns; 1 degree.
    EXPECT_NEAR(deg(psi), deg(t.dilation_angle.at(load)), 1.0) << load / kN << " kN";
    EXPECT_NEAR(deg(phi), deg(t.friction_angle.at(load)), 1.0) << load / kN << " kN";
  }
}

INSTANTIATE_TEST_SUITE_P(Ballasts, DataSurrogateAnalysed, ::testing::Values("calcite", "kieselkalk"));

}  // namespace
}  // namespace ballast::data::testing
