// The summary checks on recordings built with known B, psi and phi, so that each expected number is
// the one a curve was built with: B the slope of its loading branches, phi = atan(Q / N) of a
// constant shear force Q, psi the slope of a straight dilation.
#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/summary_check.h"

namespace ballast::analysis::diagnosis {
namespace {

constexpr double deg = 3.14159265358979323846 / 180;
constexpr double load = 400;  // N

// Two cycles from 0 to 1000 N and back to 50 N, loading and unloading at slope b.
Recording compression(double b) {
  Recording r;
  r.meta.test_kind = TestKind::compression;
  std::vector<double> t, f, p;
  auto add = [&](double force, double path) {
    t.push_back(static_cast<double>(t.size()));
    f.push_back(force);
    p.push_back(path);
  };
  double base = 0;
  for (int cycle = 0; cycle < 2; ++cycle) {
    const double from = cycle ? 50 : 0;
    for (double force = from; force <= 1000; force += 25) add(force, base + (force - from) / b);
    const double peak = base + (1000 - from) / b;
    for (double force = 975; force >= 50; force -= 25) add(force, peak - (1000 - force) / b);
    base = peak - 950 / b;
  }
  r.set(channel::time, "s", t);
  r.set(channel::normal_force, "N", f);
  r.set(channel::vertical_path, "m", p);
  return r;
}

Recording shear(double phi, double psi) {
  Recording r;
  r.meta.test_kind = TestKind::shear;
  r.meta.normal_load = load;
  std::vector<double> t, s, q, v;
  for (int k = 0; k <= 300; ++k) {
    t.push_back(k);
    s.push_back(k * 1e-4);  // 30 mm
    q.push_back(std::tan(phi) * load);
    v.push_back(-std::tan(psi) * s.back());  // vertical path is settlement: dilation is its negative
  }
  r.set(channel::time, "s", t);
  r.set(channel::shear_path, "m", s);
  r.set(channel::shear_force, "N", q);
  r.set(channel::vertical_path, "m", v);
  return r;
}

// B over 300-700 N of the branches; psi and phi over 15-25 mm of the 30 mm path (the defaults).
FeatureSettings settings() {
  FeatureSettings s;
  std::tie(s.compression.force_lo, s.compression.force_hi, s.compression.settlement_force) = std::tuple(300.0, 700.0, 500.0);
  return s;
}

std::vector<Recording> set(std::vector<double> b, std::vector<double> phi, std::vector<double> psi) {
  std::vector<Recording> out;
  for (double x : b) out.push_back(compression(x));
  for (std::size_t k = 0; k < phi.size(); ++k) out.push_back(shear(phi[k] * deg, psi[k] * deg));
  return out;
}

TEST(DiagnosisSummaryCheck, MeansInsideTheUnplantedRangeAreHidden) {
  const SummaryCheck c = summary_check(set({2e5, 3e5}, {31, 33}, {9, 11}), set({1e5, 2e5, 4e5}, {30, 32, 34}, {8, 10, 12}),
                                       settings());
  ASSERT_EQ(c.metrics.size(), 3u);
  EXPECT_EQ(c.metrics[0].key, "B");
  EXPECT_NEAR(c.metrics[0].planted_mean, 2.5e5, 1e-6 * 2.5e5);
  EXPECT_NEAR(c.metrics[0].unplanted_min, 1e5, 1e-6 * 1e5);
  EXPECT_NEAR(c.metrics[0].unplanted_max, 4e5, 1e-6 * 4e5);
  EXPECT_EQ(c.metrics[1].key, "phi at 0.4 kN");
  EXPECT_NEAR(c.metrics[1].planted_mean, 32 * deg, 1e-9);
  EXPECT_EQ(c.metrics[2].key, "psi at 0.4 kN");
  EXPECT_NEAR(c.metrics[2].planted_mean, 10 * deg, 1e-9);
  EXPECT_TRUE(c.hidden());
  EXPECT_EQ(c.words().rfind("hidden from B, psi and phi", 0), 0u) << c.words();
}

TEST(DiagnosisSummaryCheck, AMeanOutsideTheRangeIsNamedWithItsNumbers) {
  // phi 36 and 38 deg (mean 37) against unplanted 30-34; B and psi inside.
  const SummaryCheck c = summary_check(set({2e5}, {36, 38}, {9, 11}), set({1e5, 4e5}, {30, 34}, {8, 12}), settings());
  EXPECT_FALSE(c.hidden());
  EXPECT_TRUE(c.metrics[0].inside());
  EXPECT_FALSE(c.metrics[1].inside());
  EXPECT_TRUE(c.metrics[2].inside());
  EXPECT_EQ(c.words(), "visible to the summary checks: phi at 0.4 kN 37 deg outside 30-34") << c.words();
  EXPECT_FALSE(c.to_json().at("hidden").get<bool>());
}

TEST(DiagnosisSummaryCheck, OnlyMetricsBothSidesHaveAreCompared) {
  // Compression alone on the planted side: phi and psi are not compared, and B decides.
  const SummaryCheck c = summary_check(set({5e5}, {}, {}), set({1e5, 4e5}, {30, 34}, {8, 12}), settings());
  ASSERT_EQ(c.metrics.size(), 1u);
  EXPECT_FALSE(c.hidden());
  // Nothing in common: not hidden, since nothing was checked.
  const SummaryCheck none = summary_check(set({5e5}, {}, {}), set({}, {30, 34}, {8, 12}), settings());
  EXPECT_TRUE(none.metrics.empty());
  EXPECT_FALSE(none.hidden());
  EXPECT_EQ(none.words().rfind("not compared", 0), 0u) << none.words();
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
