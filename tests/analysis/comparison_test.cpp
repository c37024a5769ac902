#include "ballast/analysis/comparison.h"

#include <gtest/gtest.h>

#include <vector>

#include "ballast/analysis/error.h"
#include "ballast/analysis/recording_scale.h"
#include "synthetic.h"

namespace ballast::analysis {
namespace {

TEST(AnalysisComparison, CompressionErrorOnTimeShiftedPaths) {
  // The simulation traces the measured force with other holds and a path 1.1 times the measured
  // one: after time-shifting, (1a) / (1b) = 0.1^2 exactly, so eps_rel = 0.1.
  const auto exp = testing::compression_programme(300e6, 0.015e-3, [](int c, int l) { return std::size_t(4 + c + l); });
  auto sim = testing::compression_programme(300e6, 0.015e-3, [](int c, int l) { return std::size_t(1 + (3 * c + l) % 5); });
  for (double& p : sim.path) p *= 1.1;
  TimeShiftOptions options;
  options.method.search = AlignmentMethod::Search::exact;
  const CompressionComparison c = compare_compression({exp.time, exp.force, exp.path}, {sim.time, sim.force, sim.path}, options);
  EXPECT_NEAR(c.path_error, 0.1, 1e-12);
  EXPECT_EQ(c.dtw_distance, 0.0);
  EXPECT_EQ(c.simulated_path.size(), exp.path.size());
}

TEST(AnalysisComparison, ShearErrorsOnTheOverlapOfTwoGrids) {
  // Measured: v = 0.2 x, sf = 1 kN + 50 N/mm x on 0..30 mm (0.1 mm); simulated on 0..28 mm
  // (0.07 mm, to 28.07 mm): v = 1.2 times, sf = 0.9 times the measured. Both linear, so interpolation is
  // exact: eps_rel(v) = 0.2 and eps_rel(sf) = 0.1 up to x_end = 28.07 mm.
  std::vector<double> xe, ve, fe, xs, vs, fs;
  for (int q = 0; q <= 300; ++q) xe.push_back(0.1e-3 * q), ve.push_back(0.2 * xe.back()), fe.push_back(1e3 + 50e3 * xe.back());
  for (int q = 0; q <= 401; ++q) xs.push_back(0.07e-3 * q), vs.push_back(1.2 * 0.2 * xs.back()), fs.push_back(0.9 * (1e3 + 50e3 * xs.back()));
  const ShearComparison c = compare_shear({xe, ve, fe}, {xs, vs, fs});
  EXPECT_NEAR(c.dilation_error, 0.2, 1e-12);
  EXPECT_NEAR(c.shear_force_error, 0.1, 1e-12);
  EXPECT_NEAR(c.x_end, 28.07e-3, 1e-12);
  EXPECT_EQ(c.samples, 281u);  // 0, 0.1, ..., 28.0 mm
  const std::vector<double> back{0, 2e-3, 1e-3};
  EXPECT_THROW(compare_shear({back, back, back}, {xs, vs, fs}), AnalysisError);
}

}  // namespace
}  // namespace ballast::analysis

namespace ballast::analysis {
namespace {

// The quick profile's scales (config/paper.json: area x 0.16, height x 0.5, length x 0.4): a
// full-scale recording carried onto its box and back is the recording again.
TEST(RecordingScale, CarriesForcesAndPathsByTheirRatiosAndBack) {
  Recording r;
  r.set(channel::normal_force, "N", {1000, 30000});
  r.set(channel::shear_force, "N", {0, 6250});
  r.set(channel::vertical_path, "m", {0, 0.004});
  r.set(channel::shear_path, "m", {0, 0.025});
  r.set(channel::time, "s", {0, 10});
  r.meta.normal_load = 30000;
  const ComparisonScale quick{6.25, 2, 2.5};
  const Recording onto = scaled(r, inverse(quick));
  EXPECT_DOUBLE_EQ(onto.values(channel::normal_force)[1], 4800);
  EXPECT_DOUBLE_EQ(onto.values(channel::shear_force)[1], 1000);
  EXPECT_DOUBLE_EQ(onto.values(channel::vertical_path)[1], 0.002);
  EXPECT_DOUBLE_EQ(onto.values(channel::shear_path)[1], 0.01);
  EXPECT_DOUBLE_EQ(onto.values(channel::time)[1], 10);  // time is not a length
  EXPECT_DOUBLE_EQ(onto.meta.normal_load, 4800);
  EXPECT_DOUBLE_EQ(scaled(onto, quick).values(channel::normal_force)[1], 30000);
}

}  // namespace
}  // namespace ballast::analysis
