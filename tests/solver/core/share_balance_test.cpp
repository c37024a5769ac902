// How threads' shares follow their times (share_balance.h). The expected splits are the analytic
// balance: shares in proportion to the threads' speeds, reached by steps capped at 0.02 / threads.
#include "ballast/dem/share_balance.h"

#include <gtest/gtest.h>

namespace ballast::dem {
namespace {

// One run of the loop on threads whose speeds (work fraction per second) are `speed`.
void run_once(ShareBalance& b, std::initializer_list<double> speed) {
  const std::size_t threads = speed.size();
  std::size_t k = 0;
  for (double v : speed) {
    b.record(k, (b.boundary(k + 1, threads) - b.boundary(k, threads)) / v);
    ++k;
  }
  b.update(threads);
}

TEST(SolverShareBalance, StartsAtEqualShares) {
  const ShareBalance b;
  EXPECT_DOUBLE_EQ(b.boundary(1, 4), 0.25);
  EXPECT_DOUBLE_EQ(b.boundary(4, 4), 1.0);
  EXPECT_EQ(b.start(10, 1, 3), 3u);  // 10 / 3 rounded down, as integer shares were
  EXPECT_EQ(b.start(10, 3, 3), 10u);
}

TEST(SolverShareBalance, MovesByAtMostTheCapPerRun) {
  ShareBalance b;
  run_once(b, {3.0, 1.0});  // balanced would be 0.75; half-way is 0.625, capped at 0.5 + 0.01
  EXPECT_NEAR(b.boundary(1, 2), 0.51, 1e-12);
  run_once(b, {1.0, 1000.0});  // an outlier: thread 0 stalled
  EXPECT_NEAR(b.boundary(1, 2), 0.50, 1e-12);
}

TEST(SolverShareBalance, ConvergesToSharesInProportionToSpeed) {
  ShareBalance two, three;
  for (int i = 0; i < 200; ++i) {
    run_once(two, {3.0, 1.0});
    run_once(three, {1.0, 2.0, 3.0});
  }
  EXPECT_NEAR(two.boundary(1, 2), 0.75, 1e-9);
  EXPECT_NEAR(three.boundary(1, 3), 1.0 / 6.0, 1e-9);
  EXPECT_NEAR(three.boundary(2, 3), 0.5, 1e-9);
  EXPECT_EQ(two.start(1000, 1, 2), 750u);
}

TEST(SolverShareBalance, KeepsEveryThreadAQuarterOfAnEqualShare) {
  ShareBalance b;
  for (int i = 0; i < 200; ++i) run_once(b, {1.0, 1e-6});
  EXPECT_NEAR(1.0 - b.boundary(1, 2), 0.125, 1e-9);
}

TEST(SolverShareBalance, KeepsTheSplitWithoutATime) {
  ShareBalance b;
  run_once(b, {3.0, 1.0});
  b.record(0, 1.0);
  b.record(1, 0.0);  // nothing measured on thread 1
  b.update(2);
  EXPECT_NEAR(b.boundary(1, 2), 0.51, 1e-12);
}

TEST(SolverShareBalance, AnotherTeamSizeStartsFromEqualShares) {
  ShareBalance b;
  for (int i = 0; i < 50; ++i) run_once(b, {3.0, 1.0});
  EXPECT_DOUBLE_EQ(b.boundary(1, 4), 0.25);
  EXPECT_DOUBLE_EQ(b.boundary(1, ShareBalance::max_threads + 1), 1.0 / (ShareBalance::max_threads + 1.0));
}

}  // namespace
}  // namespace ballast::dem
