#include "ballast/analysis/dtw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ballast/analysis/error.h"

namespace ballast::analysis {
namespace {

WarpingPath path_of(std::initializer_list<std::pair<std::size_t, std::size_t>> cells) {
  WarpingPath p;
  for (auto [i, j] : cells) p.push_back({i, j});
  return p;
}

// A smooth signal with enough structure that the optimal path is not the diagonal.
std::vector<double> wave(std::size_t n, double phase) {
  std::vector<double> s(n);
  for (std::size_t k = 0; k < n; ++k) s[k] = std::sin(0.05 * k + phase) + 0.3 * std::sin(0.31 * k);
  return s;
}

TEST(AnalysisDtw, DocstringExampleOfFastdtwPackage) {
  // Expected values from the python fastdtw package's docstring, checked by hand: the cost
  // matrix |x_i - y_j| accumulates to D(4,2) = 2 along (0,0) (1,0) (2,1) (3,2) (4,2).
  const std::vector<double> x{1, 2, 3, 4, 5}, y{2, 3, 4};
  const DtwResult r = dtw(x, y);
  EXPECT_DOUBLE_EQ(r.distance, 2.0);
  EXPECT_EQ(r.path, path_of({{0, 0}, {1, 0}, {2, 1}, {3, 2}, {4, 2}}));
  EXPECT_DOUBLE_EQ(dtw_distance(x, y), 2.0);
}

TEST(AnalysisDtw, TiesPreferAdvancingXAsFastdtwDoes) {
  // All local costs are 0, so every predecessor of (1,1) ties; fastdtw's min() keeps the first
  // candidate (i-1, j), and (0,1) can only be reached from (0,0).
  const std::vector<double> x{0, 0}, y{0, 0};
  EXPECT_EQ(dtw(x, y).path, path_of({{0, 0}, {0, 1}, {1, 1}}));
}

TEST(AnalysisDtw, StepPatternsAndLocalCostsByHand) {
  // x = (1,2,3), y = (1,3); |x_i - y_j| = [[0,2],[1,1],[2,0]].
  // symmetric1: D(1,1) = 1 + min(2,1,0) = 1, D(2,1) = 0 + min(1,3,1) = 1 (tie: x first).
  // symmetric2: D(1,1) = min(2+1, 1+1, 0+2*1) = 2 (tie: y before diagonal),
  //             D(2,1) = min(2+0, 3+0, D(1,0)=1 + 0) = 1 via the diagonal from (1,0).
  const std::vector<double> x{1, 2, 3}, y{1, 3};
  const DtwResult s1 = dtw(x, y, {LocalCost::absolute, StepPattern::symmetric1});
  EXPECT_DOUBLE_EQ(s1.distance, 1.0);
  EXPECT_EQ(s1.path, path_of({{0, 0}, {1, 1}, {2, 1}}));
  const DtwResult s2 = dtw(x, y, {LocalCost::absolute, StepPattern::symmetric2});
  EXPECT_DOUBLE_EQ(s2.distance, 1.0);
  EXPECT_EQ(s2.path, path_of({{0, 0}, {1, 0}, {2, 1}}));
  // (0,3) vs (1): costs 1 and 2 absolute, 1 and 4 squared, both cells on the only path.
  const std::vector<double> a{0, 3}, b{1};
  EXPECT_DOUBLE_EQ(dtw(a, b).distance, 3.0);
  EXPECT_DOUBLE_EQ(dtw(a, b, {LocalCost::squared, StepPattern::symmetric1}).distance, 5.0);
}

TEST(AnalysisDtw, TimeWarpedCopyAlignsBackToZeroCost) {
  const std::vector<double> base = wave(300, 0.0);
  std::vector<double> warped;  // holds and skips nothing: every base sample repeated 1 to 3 times
  for (std::size_t k = 0; k < base.size(); ++k)
    for (std::size_t r = 0; r <= (k * 7) % 3; ++r) warped.push_back(base[k]);
  const DtwResult r = dtw(warped, base);
  EXPECT_EQ(r.distance, 0.0);
  for (const PathPoint& p : r.path) EXPECT_EQ(warped[p.i], base[p.j]);
  EXPECT_EQ(fastdtw(warped, base, 1).distance, 0.0);
}

TEST(AnalysisDtw, PathIsMonotoneConnectedAndCostsWhatItSays) {
  const std::vector<double> x = wave(157, 0.0), y = wave(211, 0.8);
  const DtwResult r = dtw(x, y);
  ASSERT_EQ(r.path.front(), (PathPoint{0, 0}));
  ASSERT_EQ(r.path.back(), (PathPoint{156, 210}));
  double sum = std::abs(x[0] - y[0]);
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    const std::size_t di = r.path[k].i - r.path[k - 1].i, dj = r.path[k].j - r.path[k - 1].j;
    ASSERT_TRUE((di == 1 && dj <= 1) || (di == 0 && dj == 1));
    sum += std::abs(x[r.path[k].i] - y[r.path[k].j]);
  }
  EXPECT_NEAR(sum, r.distance, 1e-12 * r.distance);
  EXPECT_DOUBLE_EQ(dtw_distance(x, y), r.distance);
}

TEST(AnalysisDtw, BandAgreesWithExactWhereItShould) {
  const std::vector<double> x = wave(400, 0.0), y = wave(400, 0.4);
  const DtwResult exact = dtw(x, y);
  // A band as wide as the matrix is the full window.
  const DtwResult wide = dtw(x, y, sakoe_chiba_window(400, 400, 400));
  EXPECT_EQ(wide.distance, exact.distance);
  EXPECT_EQ(wide.path, exact.path);
  // A band that contains the optimal path finds the same optimum.
  std::size_t deviation = 0;
  for (const PathPoint& p : exact.path) deviation = std::max(deviation, p.i > p.j ? p.i - p.j : p.j - p.i);
  EXPECT_DOUBLE_EQ(dtw(x, y, sakoe_chiba_window(400, 400, deviation)).distance, exact.distance);
  // A narrower band can only cost more.
  if (deviation > 0) {
    EXPECT_GT(dtw_distance(x, y, sakoe_chiba_window(400, 400, deviation - 1)), exact.distance);
  }
  // Radius 0 on equal lengths is the sum of pointwise differences.
  double pointwise = 0;
  for (std::size_t k = 0; k < x.size(); ++k) pointwise += std::abs(x[k] - y[k]);
  EXPECT_NEAR(dtw_distance(x, y, sakoe_chiba_window(400, 400, 0)), pointwise, 1e-12 * pointwise);
}

TEST(AnalysisDtw, FastDtwAgreesWithExactWhereItShould) {
  const std::vector<double> x = wave(333, 0.0), y = wave(290, 0.6);
  const DtwResult exact = dtw(x, y);
  // Series shorter than radius + 2 are aligned exactly.
  const DtwResult r_big = fastdtw(x, y, 400);
  EXPECT_EQ(r_big.distance, exact.distance);
  EXPECT_EQ(r_big.path, exact.path);
  // FastDTW searches a subset of the matrix: never cheaper, and exact for a generous radius.
  EXPECT_GE(fastdtw(x, y, 1).distance, exact.distance);
  EXPECT_DOUBLE_EQ(fastdtw(x, y, 30).distance, exact.distance);
}

TEST(AnalysisDtw, FastDtwMatchesThePythonPackage) {
  // Expected distance and path from the python fastdtw package's own pure-Python functions
  // (__fastdtw, __reduce_by_half, __expand_window, __dtw, run verbatim on these lists with
  // dist = abs, radius 1). Exact DTW costs 28 here, so the coarse-to-fine search really
  // constrains the path; y's odd length exercises the dropped last sample.
  const std::vector<double> x{6, 4, 6, 9, 6, 0, 6, 2, 3, 0, 7, 9, 8, 6};
  const std::vector<double> y{8, 3, 0, 7, 8, 4, 8, 5, 3, 1, 9, 4, 1, 3, 0, 0, 8};
  const DtwResult r = fastdtw(x, y, 1);
  EXPECT_DOUBLE_EQ(r.distance, 45.0);
  EXPECT_EQ(r.path, path_of({{0, 0}, {1, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {4, 6}, {4, 7}, {5, 8}, {5, 9},
                             {6, 10}, {7, 11}, {8, 12}, {8, 13}, {9, 13}, {10, 14}, {10, 15}, {11, 16},
                             {12, 16}, {13, 16}}));
  EXPECT_DOUBLE_EQ(dtw(x, y).distance, 28.0);
}

TEST(AnalysisDtw, ProjectedWindowCoversTheCoarsePathWidened) {
  // Coarse path of a 2 x 2 problem along the diagonal, radius 1: every coarse cell is within
  // one cell of the path, so the fine 4 x 5 window is full.
  const WarpingWindow w = project_window(path_of({{0, 0}, {1, 1}}), 4, 5, 1);
  EXPECT_EQ(w.cells(), 20u);
  // Radius 0: coarse row 0 -> columns 0..1, row 1 -> columns 2..3; the fifth column is added
  // to the last row so that the corner stays reachable.
  const WarpingWindow w0 = project_window(path_of({{0, 0}, {1, 1}}), 4, 5, 0);
  EXPECT_EQ(w0.lo, (std::vector<std::size_t>{0, 0, 2, 2}));
  EXPECT_EQ(w0.hi, (std::vector<std::size_t>{1, 1, 3, 4}));
}

TEST(AnalysisDtw, BadInputIsRejectedWithAClearMessage) {
  const std::vector<double> ok{1, 2, 3}, empty{}, nan{1, NAN, 3};
  EXPECT_THROW(dtw(empty, ok), AnalysisError);
  try {
    dtw(ok, nan);
    FAIL() << "NaN accepted";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1"), std::string::npos) << e.what();
  }
  // A zero-radius band cannot connect 5 rows to 12 columns.
  const std::vector<double> five(5, 1.0), twelve(12, 1.0);
  try {
    dtw(five, twelve, sakoe_chiba_window(5, 12, 0));
    FAIL() << "impossible window accepted";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("admits no path"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dtw(ok, ok, full_window(3, 4)), AnalysisError);
  EXPECT_THROW(fastdtw(ok, empty, 1), AnalysisError);
}

}  // namespace
}  // namespace ballast::analysis
