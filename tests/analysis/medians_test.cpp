#include <gtest/gtest.h>

#include <vector>

#include "ballast/analysis/alignment.h"
#include "ballast/analysis/error.h"
#include "ballast/analysis/grid_resample.h"
#include "ballast/analysis/shear_median.h"
#include "ballast/analysis/time_shifted_median.h"
#include "synthetic.h"

namespace ballast::analysis {
namespace {

using testing::compression_programme;
using testing::Programme;

ForcePathSeries view(const Programme& p) { return {p.time, p.force, p.path}; }

// Three tests of one force-path curve whose holds last differently long.
std::vector<Programme> three_timings() {
  return {compression_programme(300e6, 0.015e-3, [](int c, int l) { return std::size_t(5 + c + 2 * l); }),
          compression_programme(300e6, 0.015e-3, [](int c, int l) { return std::size_t(9 + (c * l) % 4); }),
          compression_programme(300e6, 0.015e-3, [](int c, int l) { return std::size_t(2 + 3 * ((c + l) % 3)); })};
}

TEST(AnalysisMedians, ReferenceMapAndWarpFollowThePath) {
  // Path (0,0) (1,0) (2,1) (3,2) (4,2): reference sample 0 <- series 0..1, 1 <- 2, 2 <- 3..4.
  const WarpingPath path{{0, 0}, {1, 0}, {2, 1}, {3, 2}, {4, 2}};
  const ReferenceMap map = reference_map(path, 3);
  EXPECT_EQ(map.first, (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(map.last, (std::vector<std::size_t>{1, 2, 4}));
  const std::vector<double> v{10, 20, 30, 40, 50};
  EXPECT_EQ(warp_to_reference(v, map, RunValue::first), (std::vector<double>{10, 30, 40}));
  EXPECT_EQ(warp_to_reference(v, map, RunValue::last), (std::vector<double>{20, 30, 50}));
  EXPECT_EQ(warp_to_reference(v, map, RunValue::mean), (std::vector<double>{15, 30, 45}));
  EXPECT_THROW(reference_map(path, 4), AnalysisError);
  EXPECT_THROW(warp_to_reference(std::vector<double>{1, 2}, map, RunValue::first), AnalysisError);
}

TEST(AnalysisMedians, TimeShiftedMedianOfOneCurveWithDifferentHoldsIsThatCurve) {
  // Every test traces the same force-path curve, only the holds differ: aligned by force, each
  // carries exactly the reference's path, so the median is the reference curve itself.
  const std::vector<Programme> tests = three_timings();
  const std::vector<ForcePathSeries> views{view(tests[0]), view(tests[1]), view(tests[2])};
  for (const RunValue how : {RunValue::first, RunValue::last, RunValue::mean})
    for (std::size_t reference = 0; reference < 3; ++reference) {
      TimeShiftOptions options;
      options.method.search = AlignmentMethod::Search::exact;
      options.run_value = how;
      const TimeShiftedMedian m = time_shifted_median(views, reference, options);
      EXPECT_EQ(m.time, tests[reference].time);
      EXPECT_EQ(m.force, tests[reference].force);
      ASSERT_EQ(m.path.size(), tests[reference].path.size());
      for (std::size_t k = 0; k < m.path.size(); ++k) ASSERT_NEAR(m.path[k], tests[reference].path[k], 1e-15);
      for (const AlignedTest& a : m.aligned) EXPECT_EQ(a.dtw_distance, 0.0);
    }
}

TEST(AnalysisMedians, TimeShiftedMedianTakesThePointwiseMedian) {
  // The same timing, paths scaled by 0.9, 1.0 and 1.3: the alignment is the identity and the
  // median path is the middle one.
  Programme a = three_timings()[0], b = a, c = a;
  for (double& p : a.path) p *= 0.9;
  for (double& p : c.path) p *= 1.3;
  TimeShiftOptions options;  // the default: FastDTW, radius 1
  const TimeShiftedMedian m = time_shifted_median({view(c), view(a), view(b)}, 0, options);
  for (std::size_t k = 0; k < m.path.size(); ++k) ASSERT_NEAR(m.path[k], b.path[k], 1e-15);
}

TEST(AnalysisMedians, MedoidIsTheTestClosestToAllOthers) {
  // Force series 0, 1 and 10 times a base: the middle one is nearest to both others.
  Programme base = three_timings()[0], small = base, large = base;
  for (double& f : small.force) f *= 0.5;
  for (double& f : large.force) f *= 3.0;
  EXPECT_EQ(medoid_reference({view(small), view(large), view(base)}, AlignmentMethod{}), 2u);
}

TEST(AnalysisMedians, GridResampleInterpolatesAndIgnoresBackwardJitter) {
  // y = 2x sampled at x = 0.05, 0.35, 0.3 (a step back), 0.95: grid 0.1 covers 0.1 .. 0.9.
  const std::vector<double> x{0.05, 0.35, 0.3, 0.95}, y{0.1, 0.7, 99.0, 1.9};
  const GridSeries g = resample_on_grid(x, y, 0.1);
  EXPECT_EQ(g.first, 1u);
  ASSERT_EQ(g.values.size(), 9u);
  for (std::size_t q = 0; q < 9; ++q) EXPECT_NEAR(g.values[q], 0.2 * (q + 1), 1e-12);
  EXPECT_THROW(resample_on_grid(std::vector<double>{0.01, 0.02}, std::vector<double>{1, 2}, 0.1), AnalysisError);
  EXPECT_THROW(grid_median({{0, {1.0}}, {5, {1.0}}}), AnalysisError);  // points 1..4 uncovered
}

TEST(AnalysisMedians, ShearMedianLetsTestsStoppedEarlyContributeWhereTheyHaveData) {
  // Base shear force 1 kN + 100 N/mm x and settlement -0.1 x; tests offset by +10 N, -10 N and
  // 0 N, sampled at different abscissae, the third stopped at 20 mm and starting at a 0.3 mm
  // offset (removed by zero_at_start). The median is the base everywhere; 3 contributors up to
  // 20 mm, 2 beyond.
  struct Test {
    std::vector<double> x, f, v, n;
  };
  auto make = [](double offset_n, double dx, double x_end, double x0) {
    Test t;
    for (double s = 0; s <= x_end + 1e-12; s += dx) {
      t.x.push_back(x0 + s);
      t.f.push_back(1e3 + 100e3 * s + offset_n);
      t.v.push_back(-0.1 * s);
      t.n.push_back(20e3);
    }
    return t;
  };
  const std::vector<Test> tests{make(10, 0.03e-3, 30e-3, 0), make(-10, 0.07e-3, 30e-3, 0),
                                make(0, 0.05e-3, 20e-3, 0.3e-3)};
  std::vector<ShearSeries> series;
  for (const Test& t : tests) series.push_back({t.x, t.f, t.v, t.n});
  const ShearMedian m = shear_median(series);
  ASSERT_GT(m.shear_path.size(), 250u);
  for (std::size_t q = 0; q < m.shear_path.size(); ++q) {
    const double s = m.shear_path[q];
    ASSERT_NEAR(m.shear_force[q], 1e3 + 100e3 * s, 1e-6) << "at " << s;
    ASSERT_NEAR(m.vertical_path[q], -0.1 * s, 1e-12);
    ASSERT_EQ(m.contributors[q], s <= 20e-3 + 1e-12 ? 3.0 : 2.0) << "at " << s;
    ASSERT_EQ(m.normal_force[q], 20e3);
  }
  EXPECT_NEAR(m.shear_path.front(), 0.0, 1e-15);
  EXPECT_NEAR(m.shear_path.back(), 29.96e-3, 0.1e-3);  // the last grid point covered by a 0.07 mm sampling
}

TEST(AnalysisMedians, BadInputIsRejectedWithAClearMessage) {
  const Programme p = three_timings()[0];
  EXPECT_THROW(time_shifted_median({}, 0), AnalysisError);
  EXPECT_THROW(time_shifted_median({view(p)}, 1), AnalysisError);
  std::vector<double> short_path(p.path.begin(), p.path.end() - 1);
  try {
    time_shifted_median({view(p), {p.time, p.force, short_path}}, 0);
    FAIL() << "unequal channel lengths accepted";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("test 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(shear_median({}), AnalysisError);
}

}  // namespace
}  // namespace ballast::analysis
