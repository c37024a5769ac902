// The surrogate set against the numbers the paper publishes, computed directly from the parsed
// recordings (support/direct_metrics.h), i.e. through the same text parser the Zenodo files use.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "direct_metrics.h"
#include "surrogate_fixture.h"

namespace ballast::data::testing {
namespace {

constexpr double kN = 1e3, mm = 1e-3, kN_per_mm = 1e6;
double deg(double rad) { return rad * 180 / std::numbers::pi; }

const BallastTargets& targets_of(const std::string& ballast) {
  for (const auto& b : paper_surrogate_set().request.targets.ballasts)
    if (b.name == ballast) return b;
  throw std::runtime_error("no targets for " + ballast);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class DataSurrogateBallast : public ::testing::TestWithParam<std::string> {};

TEST(DataSurrogate, HasThePapersTestCountsAllFlaggedAsSurrogate) {
  const auto& set = paper_surrogate_set();
  // Sect. 2: nine compression tests per ballast; three shear tests per normal load and ballast.
  for (const std::string b : {"calcite", "kieselkalk"}) {
    EXPECT_EQ(set.select(b, TestKind::compression).size(), 9u) << b;
    for (double load : {10 * kN, 20 * kN, 30 * kN}) EXPECT_EQ(set.select(b, TestKind::shear, load).size(), 3u) << b;
  }
  for (const auto& r : set.recordings) {
    EXPECT_TRUE(r.meta.is_surrogate());
    EXPECT_NE(r.meta.note.find("surrogate: constructed, not measured"), std::string::npos);
    EXPECT_NE(r.meta.seed, 0u);
  }
  for (const auto& f : set.manifest.files) EXPECT_EQ(slurp(set.dir / f.path).rfind("# source: surrogate\n", 0), 0u);
}

TEST(DataSurrogate, SamplesAtHalfAHertz) {
  // Sect. 2: "sampling frequency of 0.5 Hz".
  for (const auto& r : paper_surrogate_set().recordings) {
    const auto& t = r.values(channel::time);
    for (std::size_t i = 1; i < t.size(); ++i) ASSERT_NEAR(t[i] - t[i - 1], 2.0, 1e-9);
  }
}

TEST_P(DataSurrogateBallast, LoadingSlopesSpanThePublishedRangeWithThePublishedMedian) {
  const BallastTargets& t = targets_of(GetParam());
  std::vector<double> slopes;
  for (const Recording* r : paper_surrogate_set().select(GetParam(), TestKind::compression))
    slopes.push_back(loading_slope(*r, 15 * kN, 25 * kN));
  std::sort(slopes.begin(), slopes.end());
  // Sect. 2.1 ranges and Table 2 medians; 3 % covers sensor noise and creep during the holds.
  EXPECT_NEAR(median(slopes), t.b_median, 0.03 * t.b_median);
  EXPECT_NEAR(slopes.front(), t.b_min, 0.03 * t.b_min);
  EXPECT_NEAR(slopes.back(), t.b_max, 0.03 * t.b_max);
}

TEST_P(DataSurrogateBallast, EveryLoadingCycleHasTheSameSlope) {
  // The surrogate's construction: B is the test's stiffness on every loading branch, the first one
  // included (its initial path is spent below 15 kN). A single branch scatters by up to 15 % where a
  // manually held level falls just outside 15..25 kN and leaves few samples in the window.
  for (const Recording* r : paper_surrogate_set().select(GetParam(), TestKind::compression)) {
    const auto branches = loading_branches(*r);
    ASSERT_EQ(branches.size(), 4u);
    const double overall = loading_slope(*r, 15 * kN, 25 * kN);
    for (const auto& b : branches) EXPECT_NEAR(loading_slope(*r, b, 15 * kN, 25 * kN), overall, 0.15 * overall);
  }
}

TEST_P(DataSurrogateBallast, InitialPathBelowOneMillimetreAndVarying) {
  // Sect. 2.1: the initial path until the first force maximum varies considerably but is < 1 mm.
  std::vector<double> initial;
  for (const Recording* r : paper_surrogate_set().select(GetParam(), TestKind::compression)) {
    const auto first = loading_branches(*r).front();
    initial.push_back(r->values(channel::vertical_path)[first.back()] - r->values(channel::vertical_path)[first.front()]);
  }
  for (double p : initial) EXPECT_LT(p, 1 * mm);
  const auto [lo, hi] = std::minmax_element(initial.begin(), initial.end());
  EXPECT_GT(*hi - *lo, 0.4 * mm);
}

TEST_P(DataSurrogateBallast, SettlementBetweenCyclesIsAboutFifteenMicrometres) {
  // Sect. 2.1: "The path increment (settlement) between the loading cycles ... about 0.015 mm".
  std::vector<double> increments;
  for (const Recording* r : paper_surrogate_set().select(GetParam(), TestKind::compression)) {
    const auto p = path_at_force(*r, 20 * kN);
    ASSERT_EQ(p.size(), 4u);
    for (std::size_t c = 2; c < p.size(); ++c) increments.push_back(p[c] - p[c - 1]);
  }
  EXPECT_NEAR(median(increments), targets_of(GetParam()).settlement_per_cycle, 0.2 * 0.015 * mm);
}

TEST_P(DataSurrogateBallast, LoadingCurveFlattensNearTheMaximumLoad) {
  // Sect. 4 / Fig. 11b: linear during most of the loading, the slope drops near the maximum.
  for (const Recording* r : paper_surrogate_set().select(GetParam(), TestKind::compression)) {
    const auto b = loading_branches(*r)[1];
    EXPECT_LT(loading_slope(*r, b, 27.5 * kN, 31 * kN), 0.75 * loading_slope(*r, b, 15 * kN, 25 * kN));
  }
}

TEST_P(DataSurrogateBallast, ManualControlShiftsTheTimingSoPointwiseMediansMisalign) {
  // Sect. 2.1: the force was controlled manually, so a level is reached at different times in
  // different tests and a plain pointwise median mixes load levels. In the last cycle the nine
  // tests are more than one hold (60 s) apart, and at some instants they sit on different levels.
  const auto tests = paper_surrogate_set().select(GetParam(), TestKind::compression);
  std::vector<double> last_cycle_start;
  std::size_t n = tests.front()->length();
  for (const Recording* r : tests) {
    last_cycle_start.push_back(r->values(channel::time)[loading_branches(*r).back().front()]);
    n = std::min(n, r->length());
  }
  const auto [lo, hi] = std::minmax_element(last_cycle_start.begin(), last_cycle_start.end());
  EXPECT_GT(*hi - *lo, 60.0);
  std::size_t mixed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double f_lo = 1e9, f_hi = -1e9;
    for (const Recording* r : tests) f_lo = std::min(f_lo, r->values(channel::normal_force)[i]), f_hi = std::max(f_hi, r->values(channel::normal_force)[i]);
    mixed += f_hi - f_lo > 4.5 * kN;
  }
  EXPECT_GT(double(mixed) / double(n), 0.3);
}

TEST_P(DataSurrogateBallast, ShearMediansHaveThePublishedFrictionAndDilationAngles) {
  const BallastTargets& t = targets_of(GetParam());
  for (double load : {10 * kN, 20 * kN, 30 * kN}) {
    std::vector<Recording> repeats;
    for (const Recording* r : paper_surrogate_set().select(GetParam(), TestKind::shear, load)) repeats.push_back(*r);
    const double phi = friction_angle_of_median(repeats, 15 * mm, 25 * mm);
    const double psi = dilation_angle_of_median(repeats, 15 * mm, 25 * mm);
    std::cout << GetParam() << " " << load / kN << " kN: phi " << deg(phi) << " psi " << deg(psi) << "\n";
    // Table 4 and Table 3 "exp" columns; 0.5 deg covers the noise the median does not remove.
    EXPECT_NEAR(deg(phi), deg(t.friction_angle.at(load)), 0.5);
    EXPECT_NEAR(deg(psi), deg(t.dilation_angle.at(load)), 0.5);
  }
}

TEST_P(DataSurrogateBallast, ShearCurvesContractThenDilateAndGrowWithoutPeak) {
  // Sect. 2.2: "low initial contraction, followed by dilation"; shear force curves "do not show a
  // clear maximum at the beginning of the test but grow monotonically".
  for (double load : {10 * kN, 20 * kN, 30 * kN})
    for (const Recording* r : paper_surrogate_set().select(GetParam(), TestKind::shear, load)) {
      const auto& x = r->values(channel::shear_path);
      const auto& settlement = r->values(channel::vertical_path);
      const auto& fs = r->values(channel::shear_force);
      double deepest = 0, early_peak = 0;
      std::vector<double> window;
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i] < 5 * mm) deepest = std::max(deepest, settlement[i] - settlement[0]);
        if (x[i] < 10 * mm) early_peak = std::max(early_peak, fs[i]);
        if (x[i] >= 15 * mm && x[i] <= 25 * mm) window.push_back(fs[i]);
      }
      EXPECT_GT(deepest, 0.05 * mm);
      EXPECT_LT(deepest, 1 * mm);
      EXPECT_LT(settlement.back() - settlement[0], -2 * mm) << "dilation by the end";
      EXPECT_LT(early_peak, median(window));
    }
}

TEST_P(DataSurrogateBallast, SomeShearTestsStopEarlyButAllPassTwentyFiveMillimetres) {
  // Sect. 2.2: planned 30 mm, "in some cases tests had to be stopped earlier due to high tilting".
  int stopped = 0;
  for (double load : {10 * kN, 20 * kN, 30 * kN})
    for (const Recording* r : paper_surrogate_set().select(GetParam(), TestKind::shear, load)) {
      const double end = r->values(channel::shear_path).back();
      EXPECT_GT(end, 25 * mm);
      if (end < 29.5 * mm) {
        ++stopped;
        EXPECT_GT(r->values(channel::plate_tilt).back(), 0.9 * 0.0175) << "stopped because the plate tilted";
      }
    }
  EXPECT_GE(stopped, 1);
}

INSTANTIATE_TEST_SUITE_P(Ballasts, DataSurrogateBallast, ::testing::Values("calcite", "kieselkalk"));

TEST(DataSurrogate, SameSeedSameFilesOtherSeedOtherFiles) {
  const auto dir = std::filesystem::temp_directory_path() / ("ballast-surrogate-seed-" + std::to_string(::getpid()));
  const auto& set = paper_surrogate_set();
  const Manifest again = write_surrogate_set(set.request, dir / "same");
  SurrogateRequest other = set.request;
  other.seed += 1;
  const Manifest different = write_surrogate_set(other, dir / "other");
  ASSERT_EQ(again.files.size(), set.manifest.files.size());
  for (const auto& f : set.manifest.files) {
    EXPECT_EQ(slurp(dir / "same" / f.path), slurp(set.dir / f.path)) << f.path;
    EXPECT_NE(slurp(dir / "other" / f.path), slurp(set.dir / f.path)) << f.path;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ballast::data::testing
