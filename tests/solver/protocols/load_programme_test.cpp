// The load programme (control/load_programme.h): ramps at their rate, holds at their level, waiting
// for a specimen that lags. Expected numbers are worked by hand from the segments.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ballast/dem/control/load_programme.h"

namespace ballast::dem {
namespace {

constexpr double dt = 1e-4;

// Runs the programme on an ideal specimen (it carries the target at once) and returns the time taken.
double run_ideal(LoadProgramme& p) {
  double t = 0;
  while (!p.finished()) {
    p.advance(p.target(), dt);
    t += dt;
  }
  return t;
}

TEST(LoadProgramme, IdealSpecimenFollowsRampsAndHoldsAtTheirRates) {
  LoadProgramme p({});
  p.ramp_to(1000, 500).hold(1.0).ramp_to(200, 2000).hold(0.5);
  // 1000 N at 500 N/s = 2 s, hold 1 s, 800 N at 2000 N/s = 0.4 s, hold 0.5 s: 3.9 s.
  EXPECT_NEAR(p.remaining_time(), 3.9, 1e-12);
  double t = 0;
  while (t < 1.0 - dt / 2) {
    p.advance(p.target(), dt);
    t += dt;
  }
  EXPECT_NEAR(p.target(), 500, 1e-6);  // halfway up the first ramp
  EXPECT_TRUE(p.ramping());
  EXPECT_NEAR(p.remaining_time(), 2.9, 1e-9);
  const double rest = run_ideal(p);
  EXPECT_NEAR(t + rest, 3.9, 5 * dt);  // each of the four segments ends on a whole step
  EXPECT_DOUBLE_EQ(p.target(), 200);
  EXPECT_TRUE(p.finished());
}

TEST(LoadProgramme, RampWaitsForALaggingSpecimenAndTheHoldStartsAtTheLevel) {
  LoadProgramme p({}, 0.01);
  p.ramp_to(1000, 1e6).hold(0.1);
  for (int k = 0; k < 100; ++k) p.advance(0.0, dt);  // the specimen carries nothing
  EXPECT_DOUBLE_EQ(p.target(), 10.0);                // 1 % of the level ahead of the measured force
  EXPECT_TRUE(p.ramping());
  for (int k = 0; k < 100; ++k) p.advance(995.0, dt);
  EXPECT_DOUBLE_EQ(p.target(), 1000.0);
  EXPECT_FALSE(p.ramping());  // holding now: the hold began only once the level was reached
  EXPECT_EQ(p.segment(), 1u);
}

TEST(LoadProgramme, UnloadingWaitsForTheForceToComeDown) {
  LoadProgramme p({}, 0.01);
  p.ramp_to(1000, 1e9).ramp_to(0, 1e9);
  p.advance(1000, dt);
  EXPECT_EQ(p.segment(), 1u);
  for (int k = 0; k < 10; ++k) p.advance(1000.0, dt);  // the specimen does not let go
  EXPECT_DOUBLE_EQ(p.target(), 990.0);                 // unloading to zero: 1 % of the ramp's start below
  p.advance(0.0, dt);
  EXPECT_TRUE(p.finished());
  LoadProgramme q({}, 0.01);
  q.ramp_to(1000, 1e9).ramp_to(40, 1e9);
  q.advance(1000, dt);
  q.advance(1000, dt);
  EXPECT_DOUBLE_EQ(q.target(), 999.6);  // unloading to 40 N: 1 % of 40 N below the force
}

TEST(LoadProgramme, SavedStateContinuesIdentically) {
  LoadProgramme a({});
  a.ramp_to(800, 300).hold(0.3).ramp_to(100, 900);
  for (int k = 0; k < 12345; ++k) a.advance(0.7 * a.target(), dt);
  LoadProgramme b({});
  b.ramp_to(800, 300).hold(0.3).ramp_to(100, 900);
  b.load(a.save());
  for (int k = 0; k < 20000; ++k) {
    a.advance(0.99 * a.target(), dt);
    b.advance(0.99 * b.target(), dt);
    ASSERT_EQ(a.target(), b.target()) << "step " << k;
  }
  EXPECT_EQ(a.describe(), b.describe());
}

TEST(LoadProgramme, RejectsBadSegments) {
  LoadProgramme p({});
  EXPECT_THROW(p.ramp_to(100, 0), std::invalid_argument);
  EXPECT_THROW(p.ramp_to(-1, 10), std::invalid_argument);
  EXPECT_THROW(p.hold(-1), std::invalid_argument);
  EXPECT_THROW(LoadProgramme({}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::dem
