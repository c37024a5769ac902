// Residual features on curves built piecewise from known slopes, so each expected number is the
// slope or length the curve was built with.
#include <cmath>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/features.h"

namespace ballast::analysis::diagnosis {
namespace {

constexpr double top = 1000, trough = 50, knee = 550;          // N
constexpr double k_virgin = 1e5, k_low = 4e5, k_high = 2e5;    // N/m, loading below / above the knee
constexpr double k_unload = 8e5, creep = 2e-5;                 // N/m; m gained in each top hold

struct Curve {
  std::vector<double> t, f, p;
  void add(double force, double path) {
    t.push_back(static_cast<double>(t.size()));
    f.push_back(force);
    p.push_back(path);
  }
};

// Four cycles: a virgin branch from 0, three reloadings from `trough` (so that the median settlement
// is a reloading one, not the virgin branch's larger step); forces on a 25 N grid so that
// no ramp sample falls inside the 98 % band of the hold.
Curve cycles() {
  Curve c;
  double path = 0;
  for (int cycle = 0; cycle < 4; ++cycle) {
    const double from = cycle == 0 ? 0 : trough;
    const double base = path;
    for (double f = from; f <= top + 1e-9; f += 25) {
      if (cycle == 0) path = base + f / k_virgin;
      else path = base + std::min(f, knee) / k_low - from / k_low + std::max(0.0, f - knee) / k_high;
      c.add(f, path);
    }
    for (int k = 1; k <= 10; ++k) c.add(top, path + creep * k / 10.0);
    path += creep;
    const double peak_path = path;
    for (double f = top - 25; f >= trough - 1e-9; f -= 25) {
      path = peak_path - (top - f) / k_unload;
      c.add(f, path);
    }
  }
  return c;
}

Recording compression_recording(const Curve& c) {
  Recording r;
  r.meta.test_kind = TestKind::compression;
  r.set(channel::time, "s", c.t);
  r.set(channel::normal_force, "N", c.f);
  r.set(channel::vertical_path, "m", c.p);
  return r;
}

FeatureSettings settings() {
  FeatureSettings s;
  s.compression.force_lo = 300;
  s.compression.force_hi = 500;
  s.compression.settlement_force = 437.5;
  return s;
}

TEST(DiagnosisFeatures, CompressionPhasesHaveTheSlopesTheCurveWasBuiltWith) {
  const auto f = compression_features(compression_recording(cycles()), settings(), "synthetic");
  EXPECT_NEAR(f.at("loading_slope_low"), k_low, 1e-6 * k_low);
  EXPECT_NEAR(f.at("loading_slope_high"), k_high, 1e-6 * k_high);
  EXPECT_NEAR(f.at("unloading_slope"), k_unload, 1e-6 * k_unload);
  EXPECT_NEAR(f.at("hold_creep"), creep, 1e-12);
  // Reloading from the trough to the top and back: (knee - trough)/k_low + (top - knee)/k_high
  // + creep - (top - trough)/k_unload per cycle (the median of the three increments).
  const double settlement = (knee - trough) / k_low + (top - knee) / k_high + creep - (top - trough) / k_unload;
  EXPECT_NEAR(f.at("settlement"), settlement, 1e-12);
  EXPECT_NEAR(f.at("initial_path"), 0.98 * top / k_virgin, 1e-12);  // the virgin branch to 98 % of its peak
}

// The plate turns in proportion to the force, above a constant angle that stands for the sensors'
// noise floor: the feature is the turn from the trough to the top hold, without the floor (the
// median over cycles: the three reloadings from `trough`, not the virgin branch from 0).
TEST(DiagnosisFeatures, PlateTiltIsTheTurnFromTroughToTopLoadWithoutTheFloor) {
  const Curve c = cycles();
  constexpr double floor = 3e-5, per_newton = 2e-6;  // rad, rad/N
  std::vector<double> tilt;
  for (double f : c.f) tilt.push_back(floor + per_newton * f);
  Recording r = compression_recording(c);
  EXPECT_FALSE(compression_features(r, settings(), "synthetic").contains("plate_tilt"));
  r.set(channel::plate_tilt, "rad", tilt);
  EXPECT_NEAR(compression_features(r, settings(), "synthetic").at("plate_tilt"), per_newton * (top - trough), 1e-15);
  r.set(channel::plate_tilt, "rad", std::vector<double>(c.f.size(), floor));
  EXPECT_EQ(compression_features(r, settings(), "synthetic").at("plate_tilt"), 0.0);
}

// A test whose specimen gave way through every reloading branch (the force falls from the first
// sample above the trough to zero) has no reloading slopes, and still its other features.
TEST(DiagnosisFeatures, ASlopeWithoutTwoSamplesIsLeftOut) {
  Curve c;
  double path = 0;
  for (int cycle = 0; cycle < 3; ++cycle) {
    for (double f = cycle == 0 ? 0 : trough; f <= top + 1e-9; f += cycle == 0 ? 25 : top - trough) {
      path += 25 / k_virgin;
      c.add(f, path);
    }
    for (int k = 1; k <= 10; ++k) c.add(top, path + creep * k / 10.0);
    path += creep;
    for (double f = top - 25; f >= trough - 1e-9; f -= 25) c.add(f, path -= 25 / k_unload);
  }
  const auto f = compression_features(compression_recording(c), settings(), "synthetic");
  EXPECT_FALSE(f.contains("loading_slope_low"));
  EXPECT_FALSE(f.contains("loading_slope_high"));
  EXPECT_NEAR(f.at("unloading_slope"), k_unload, 1e-6 * k_unload);
  EXPECT_NEAR(f.at("hold_creep"), creep, 1e-12);
}

TEST(DiagnosisFeatures, ShearFeaturesOfAPiecewiseLinearTest) {
  const double normal = 2000, k = 4e5, plateau = 5e-3, contraction = 0.5e-3, onset = 2e-3, tan_psi = 0.2;
  std::vector<double> s, q, z, n;
  for (int i = 0; i <= 300; ++i) {
    const double x = i * 1e-4;
    s.push_back(x);
    q.push_back(k * std::min(x, plateau));
    const double dilation = x <= onset ? -contraction * x / onset : -contraction + tan_psi * (x - onset);
    z.push_back(-dilation);
    n.push_back(normal);
  }
  Recording r;
  r.meta.test_kind = TestKind::shear;
  r.meta.normal_load = normal;
  r.set(channel::shear_path, "m", s);
  r.set(channel::shear_force, "N", q);
  r.set(channel::vertical_path, "m", z);
  r.set(channel::normal_force, "N", n);
  const auto f = shear_features(r, settings(), "synthetic");
  EXPECT_NEAR(f.at("initial_shear_slope"), k, 1e-6 * k);  // first tenth of 30 mm lies below the plateau
  EXPECT_NEAR(f.at("initial_contraction"), contraction, 1e-12);
  EXPECT_NEAR(f.at("dilation_onset"), onset, 1e-12);
  EXPECT_NEAR(f.at("dilation_angle"), std::atan(tan_psi), 1e-9);
  EXPECT_NEAR(f.at("friction_angle"), std::atan(k * plateau / normal), 1e-9);
  EXPECT_FALSE(f.contains("plate_tilt"));

  // Tilting at a constant rate over the path above a floor: the turn between the first fiftieth of
  // the path (0-0.6 mm, median 0.3 mm) and the metric window (15-25 mm, median 20 mm), to within
  // half a sample spacing (whether the sample at 0.6 mm falls inside is a matter of rounding).
  constexpr double floor = 3e-5, per_metre = 0.1;  // rad, rad/m
  std::vector<double> tilt;
  for (double x : s) tilt.push_back(floor + per_metre * x);
  r.set(channel::plate_tilt, "rad", tilt);
  EXPECT_NEAR(shear_features(r, settings(), "synthetic").at("plate_tilt"), per_metre * (20e-3 - 0.3e-3), per_metre * 0.05e-3 + 1e-12);
}

TEST(DiagnosisFeatures, TableKeysByTestAndLoadAndTrendsAcrossLoads) {
  Recording c = compression_recording(cycles());
  const FeatureTable t = feature_table({c, c}, settings());
  ASSERT_EQ(t.at("compression.loading_slope_high").size(), 2u);
  EXPECT_EQ(describe_feature("shear.10kN.dilation_angle").phase, "dilation at 10 kN");
}

TEST(DiagnosisFeatures, AFeatureNeedsTheTestItsKeyNames) {
  EXPECT_TRUE(feature_needs("compression.hold_creep", TestKind::compression, 0));
  EXPECT_FALSE(feature_needs("compression.hold_creep", TestKind::shear, 400));
  EXPECT_TRUE(feature_needs("shear.0.4kN.friction_angle", TestKind::shear, 400));
  // Keys round the load to 0.1 kN (feature_table): 450 N is 0.5 kN's test, not 0.4 kN's, and
  // 12 kN is not 1.2 kN.
  EXPECT_FALSE(feature_needs("shear.0.4kN.friction_angle", TestKind::shear, 450));
  EXPECT_FALSE(feature_needs("shear.1.2kN.friction_angle", TestKind::shear, 12000));
  EXPECT_FALSE(feature_needs("shear.0.4kN.friction_angle", TestKind::compression, 0));
  // A trend over the loads needs every shear test.
  EXPECT_TRUE(feature_needs("shear.friction_angle_trend", TestKind::shear, 1200));
  EXPECT_FALSE(feature_needs("shear.friction_angle_trend", TestKind::compression, 0));
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
