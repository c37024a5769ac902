// The joint refit's minimiser (coordinate_descent.h) on functions whose minima are known in closed form.
#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/coordinate_descent.h"
#include "ballast/analysis/error.h"

namespace ballast::analysis::diagnosis {
namespace {

// 100 (x - 1)^2 + 100 (x + y - 3)^2: a valley along x + y = 3, minimum 0 at (1, 2). From (0, 0) a
// line along y alone ends at y = 3 (value 100), and only alternating lines reach (1, 2): what a
// mechanism's main parameter and a partner it trades off against look like.
double valley(const std::vector<double>& p) {
  const double x = p[0], y = p[1];
  return 100 * (x - 1) * (x - 1) + 100 * (x + y - 3) * (x + y - 3);
}

TEST(CoordinateDescent, AlternatingLinesFollowACorrelatedValleyToItsMinimum) {
  int calls = 0;
  std::set<std::vector<double>> points;
  const auto f = [&](const std::vector<double>& p) {
    ++calls;
    EXPECT_TRUE(points.insert(p).second) << "a point was evaluated twice";
    return valley(p);
  };
  const DescentMinimum m = coordinate_descent(f, {{0, 0.5, -10, 10}, {0, 0.5, -10, 10}}, {{1e-6, 1e-4, 40}, 40});
  EXPECT_TRUE(m.converged);
  // Coordinate descent closes on a valley at 45 degrees geometrically (by half a distance per sweep
  // here): 1e-6 of gain per sweep leaves about 1e-4 of distance.
  EXPECT_NEAR(m.x[0], 1, 1e-3);
  EXPECT_NEAR(m.x[1], 2, 1e-3);
  EXPECT_LT(m.value, 1e-3);
  EXPECT_EQ(m.evaluations, calls);
  EXPECT_GT(m.sweeps, 2);
}

TEST(CoordinateDescent, TheDiagnosisSettingsStopWhenASweepGainsLessThanTheScatter) {
  // With the joint refit's settings (a chi-square of 1, 10 % of a logarithm, two sweeps) the
  // valley's value falls from 900 to within a few of its minimum.
  const DescentMinimum m = coordinate_descent(valley, {{0, std::log(2.0), -10, 10}, {0, std::log(2.0), -10, 10}});
  EXPECT_LT(m.value, 0.1 * valley({0, 0}));
  EXPECT_LE(m.sweeps, 2);
  EXPECT_LE(m.evaluations, 2 * 2 * 8 + 1);  // two sweeps of two lines of at most eight, and the start
}

TEST(CoordinateDescent, AFlatFunctionCostsOneSweepOfThreeNewPointsALine) {
  int calls = 0;
  const auto f = [&](const std::vector<double>&) {
    ++calls;
    return 5.0;
  };
  const DescentMinimum m = coordinate_descent(f, {{1, 0.5, 0, 2}, {1, 0.5, 0, 2}, {1, 0.5, 0, 2}});
  EXPECT_TRUE(m.converged);
  EXPECT_EQ(m.sweeps, 1);
  // The start, then each line's two new grid points and one step of the walk outwards that
  // line_minimum takes where the grid's best (the first of equals) is at its end.
  EXPECT_EQ(calls, 1 + 3 * 3);
  EXPECT_EQ(m.x, (std::vector<double>{1, 1, 1}));
}

TEST(CoordinateDescent, StaysInsideTheRanges) {
  // The minimum at x = 5 lies outside [0, 2]: the bound is the answer.
  const DescentMinimum m =
      coordinate_descent([](const std::vector<double>& p) { return 10 * (p[0] - 5) * (p[0] - 5); }, {{1, 0.5, 0, 2}});
  EXPECT_DOUBLE_EQ(m.x[0], 2);
}

TEST(CoordinateDescent, RefusesNoCoordinates) {
  EXPECT_THROW(coordinate_descent(valley, {}), AnalysisError);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
