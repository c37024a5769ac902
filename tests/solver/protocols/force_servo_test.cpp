// The plate servo (control/force_servo.h) against a spring "specimen" whose true tangent stiffness
// differs from the stiffness the engine reports, as it does for Hertz (tangent = 1.5 x secant kn) and
// for yielding CDM contacts (tangent well below kn). Expected behaviour from the servo's update
// e' = e (1 - gain k_true / S) worked in force_servo.h.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "ballast/dem/control/force_servo.h"
#include "ballast/dem/protocols/inertial_number.h"

namespace ballast::dem {
namespace {

constexpr double dt = 3e-6;
const SpecimenScale scale{0.09, 0.2, 0.0256, 2822.2};  // the paper's box, clump and calcite

struct Spring {
  double k_true;      // N/m, what the plate feels
  double k_reported;  // N/m, what the engine reports as S
  double contact_at;  // m, plate descent at which contact begins
  WallGroup plate;

  // One engine step: forces from the current place, then the servo, then the move.
  double step(ForceServo& servo, double time) {
    const double descent = -plate.displacement.z();
    const double penetration = descent - contact_at;
    plate.force = Vec3(0, 0, penetration > 0 ? k_true * penetration : 0.0);
    plate.stiffness = penetration > 0 ? k_reported : 0.0;
    plate.velocity = servo.velocity(plate, time, dt);
    plate.displacement += dt * plate.velocity;
    return plate.force.z();
  }
};

// A programme already holding `force` (an instant ramp that a specimen carrying it has completed).
std::shared_ptr<LoadProgramme> hold_at(double force) {
  auto p = std::make_shared<LoadProgramme>(std::vector<LoadSegment>{});
  p->ramp_to(force, 1e12).hold(1e9);
  p->advance(force, dt);
  return p;
}

TEST(ForceServo, HertzLikeContactsSettleOnTheTargetWithinAFewSteps) {
  ForceServo servo(-Vec3::UnitZ(), hold_at(10e3), {}, scale);
  Spring s{3e8, 2e8, -5e3 / 3e8, {}};  // carrying 5 kN at the start
  double f = 0;
  for (int k = 0; k < 200; ++k) f = s.step(servo, k * dt);
  // Capped at 0.4 m/s (360 N per step) for about 13 steps, then the error's fast mode shrinks by
  // 1 - 0.6 x 1.5 = 0.1 per step; what the integral gathered meanwhile leaves a slow mode (0.998 per
  // step) of under a newton.
  EXPECT_NEAR(f, 10e3, 1e-4 * 10e3);
  for (int k = 200; k < 10000; ++k) f = s.step(servo, k * dt);
  EXPECT_NEAR(f, 10e3, 1e-7 * 10e3);
}

TEST(ForceServo, StiffnessOverestimatedTenfoldStillConvergesWithoutRinging) {
  ForceServo servo(-Vec3::UnitZ(), hold_at(10e3), {}, scale);
  Spring s{2e7, 2e8, -5e3 / 2e7, {}};  // a yielding specimen: the true tangent is a tenth of kn
  double f = 0, highest = 0;
  for (int k = 0; k < 2000; ++k) {
    f = s.step(servo, k * dt);
    highest = std::max(highest, f);
  }
  EXPECT_NEAR(f, 10e3, 1e-3 * 10e3);
  // Modes 0.942 and 0.998 per step (force_servo.h with a = 0.1): no ringing, one overshoot of about
  // 3 % of the 400 N error left when the cap lets go.
  EXPECT_LE(highest, 10e3 + 0.1 * 400);
}

TEST(ForceServo, StiffnessChangingHundredfoldKeepsTheHoldWithinOnePercent) {
  ServoSettings settings;
  settings.max_speed = 0.4;  // config/paper.json
  ForceServo servo(-Vec3::UnitZ(), hold_at(5e3), settings, scale);
  Spring s{2e6, 2e6 / 1.5, 0.0, {}};
  double worst = 0;
  int reached = -1;
  for (int k = 0; k < 40000; ++k) {
    if (k == 20000) {  // unloading stiffness: 100 times the virgin one
      s.k_true = 2e8;
      s.k_reported = 2e8 / 1.5;
      s.contact_at = -s.plate.displacement.z() - 5e3 / 2e8;  // same force at the switch
    }
    const double f = s.step(servo, k * dt);
    if (reached < 0 && std::abs(f - 5e3) < 0.01 * 5e3) reached = k;
    if (reached >= 0) worst = std::max(worst, std::abs(f - 5e3) / 5e3);
  }
  // The gap of 5 kN / 2e6 N/m = 2.5 mm closes at 0.4 m/s in about 2100 steps.
  EXPECT_GT(reached, 2000);
  EXPECT_LT(reached, 3000);
  EXPECT_LT(worst, 0.01);
}

TEST(ForceServo, TracksARampAndASinkingSpecimen) {
  auto programme = std::make_shared<LoadProgramme>(std::vector<LoadSegment>{});
  programme->ramp_to(20e3, 4e5).hold(1e9);  // the paper's 400 N/s x 1000
  ForceServo servo(-Vec3::UnitZ(), programme, {}, scale);
  Spring s{3e8, 2e8, 0.0, {}};
  double worst = 0;
  for (int k = 0; k < 60000; ++k) {
    s.contact_at += 2e-3 * dt;  // the specimen contracts at 2 mm/s (shear-induced)
    const double f = s.step(servo, k * dt);
    if (k > 30000) worst = std::max(worst, std::abs(f - 20e3) / 20e3);
  }
  // The integral term removes the steady lag of 2e-3 m/s x 3e8 N/m x dt / (0.6 x 1.5) = 2 N.
  EXPECT_LT(worst, 1e-4);
}

TEST(ForceServo, SpeedIsCappedAndTheGapClosedAtMaxSpeed) {
  ServoSettings settings;
  settings.max_speed = 0.1;
  ForceServo servo(-Vec3::UnitZ(), hold_at(1e3), settings, scale);
  WallGroup plate;  // touches nothing
  EXPECT_DOUBLE_EQ(servo.velocity(plate, 0, dt).z(), -0.1);
  plate.force = Vec3(0, 0, 5e3);  // far too much: retreat, capped
  plate.stiffness = 1e6;
  EXPECT_DOUBLE_EQ(servo.velocity(plate, 0, dt).z(), 0.1);
  ForceServo unloaded(-Vec3::UnitZ(), hold_at(0.0), settings, scale);
  EXPECT_DOUBLE_EQ(unloaded.velocity(WallGroup{}, 0, dt).z(), 0.0);  // nothing to do
}

TEST(ForceServo, WhileRampingTheCapKeepsTheInertialNumberAtItsBound) {
  auto programme = std::make_shared<LoadProgramme>(std::vector<LoadSegment>{});
  programme->ramp_to(10e3, 1.0);  // a ramp that lasts
  ServoSettings settings;
  settings.max_inertial_number = 1e-3;
  ForceServo servo(-Vec3::UnitZ(), programme, settings, scale);
  const double cap = servo.speed_cap(2e3, Vec3(0, 0, -0.01));
  const double height = 0.2 - 0.01;
  EXPECT_NEAR(inertial_number(cap, height, scale.size, 2e3 / scale.area, scale.density), 1e-3, 1e-12);
  EXPECT_LT(cap, settings.max_speed);
  ForceServo holding(-Vec3::UnitZ(), hold_at(2e3), settings, scale);
  EXPECT_DOUBLE_EQ(holding.speed_cap(2e3, Vec3::Zero()), settings.max_speed);
}

TEST(ForceServo, SavedStateContinuesIdentically) {
  ForceServo a(-Vec3::UnitZ(), hold_at(10e3), {}, scale);
  Spring sa{3e8, 2e8, 0.0, {}};
  for (int k = 0; k < 777; ++k) {
    sa.contact_at += 1e-3 * dt;
    sa.step(a, k * dt);
  }
  ForceServo b(-Vec3::UnitZ(), hold_at(10e3), {}, scale);
  b.load(a.save());
  Spring sb = sa;
  for (int k = 777; k < 2000; ++k) {
    sa.contact_at += 1e-3 * dt;
    sb.contact_at += 1e-3 * dt;
    ASSERT_EQ(sa.step(a, k * dt), sb.step(b, k * dt)) << "step " << k;
  }
}

TEST(ForceServo, RejectsUnstableSettings) {
  ServoSettings s;
  s.gain = 1.4;  // above 4/3: diverges on Hertz contacts (1 - 1.4 x 1.5 < -1)
  EXPECT_THROW(validate(s), std::invalid_argument);
  s.gain = 0.5;
  s.integral_gain = 0.6;
  EXPECT_THROW(validate(s), std::invalid_argument);
  s.integral_gain = 0.01;
  s.max_speed = 0;
  EXPECT_THROW(validate(s), std::invalid_argument);
  EXPECT_THROW(ForceServo(-Vec3::UnitZ(), nullptr, {}, scale), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::dem
