// The law modifier "rolling_resistance": its closed form, and a sphere rolling on a plane, which
// Ai, Chen, Rotter & Ooi (2011, Powder Technol. 206:269, Sect. 4.1) use to check such models: at
// the cap the moment mu_r R m g opposes the rolling and, with no slip, the sphere decelerates at
//   a = mu_r R m g / (R (m + I / R^2)) = (5/7) mu_r g      (I = 2/5 m R^2).
#include <cmath>

#include <gtest/gtest.h>

#include "ballast/dem/law_registry.h"
#include "ballast/dem/modifiers/rolling_resistance.h"
#include "ballast/dem/simulation.h"
#include "test_materials.h"

namespace ballast::dem {
namespace {

TEST(SolverRollingResistance, SpringThenCapInTheTangentPlane) {
  const RollingParams p{0.1, 2.25};
  const Vec3 n(0, 0, 1);
  const double kn = 1e7, r = 5e-3, fn = 10, dt = 1e-6;
  const double kr = 2.25 * 0.01 * r * r * kn;  // 5.625e-3 N m/rad
  // A relative turn about y, plus a spin about the normal that the moment ignores.
  const Vec3 w(3, 0.5, 7);
  const Vec3 m = rolling_moment(Vec3::Zero(), n, w, kn, r, fn, dt, p);
  EXPECT_NEAR(m.x(), -kr * dt * 3, 1e-18);
  EXPECT_NEAR(m.y(), -kr * dt * 0.5, 1e-18);
  EXPECT_EQ(m.z(), 0);
  // A stored moment with a normal part (the normal turned) keeps only its tangential part.
  const Vec3 carried = rolling_moment(Vec3(1e-4, 0, 2e-4), n, Vec3::Zero(), kn, r, fn, dt, p);
  EXPECT_EQ(carried, Vec3(1e-4, 0, 0));
  // The cap mu_r R F_n = 5e-3 N m, reached along the spring's direction.
  const Vec3 capped = rolling_moment(Vec3(-4e-3, 0, 0), n, Vec3(1e6, 0, 0), kn, r, fn, dt, p);
  EXPECT_NEAR(capped.norm(), 0.1 * r * fn, 1e-15);
  EXPECT_LT(capped.x(), 0);
  EXPECT_EQ(rolling_moment(Vec3(1, 0, 0), n, w, kn, r, 0, dt, p), Vec3::Zero());  // no force, no moment
}

TEST(SolverRollingResistance, OptionsNameTheirKeyAndRange) {
  EXPECT_THROW(parse_rolling({{"coefficient", 0.5}}, "law"), ConfigError);  // above 0.4
  EXPECT_THROW(parse_rolling({{"coefficient", 0.1}, {"stifness_factor", 1}}, "law"), ConfigError);
  try {
    make_force_loop("hertz_mindlin", {{"rolling_resistance", {{"coefficient", "big"}}}}, "scenario.json: law");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.json: law.rolling_resistance.coefficient"), std::string::npos)
        << e.what();
  }
  const auto loop = make_force_loop("cdm", {{"rolling_resistance", {{"coefficient", 0.1}}}}, "law");
  EXPECT_STREQ(loop->law(), "cdm");  // the law never saw the modifier's block
}

struct Rolling {
  double deceleration;  // m/s2, fitted over the window
  double slip;          // m/s, |v - w R| at the end
};

// A calcite sphere settled on a steel floor, then set rolling along x at 0.1 m/s without slip.
Rolling roll(const nlohmann::json& options) {
  Simulation sim("hertz_mindlin", options);
  const auto calcite = sim.add_material(testing::calcite());
  const auto steel = sim.add_material(testing::steel());
  Wall floor;
  floor.material = steel;
  floor.group = sim.add_wall_group("floor");
  sim.add_wall(floor);
  const double r = 5e-3, g = 9.81, v0 = 0.1;
  const auto id = sim.add_sphere(Vec3(0, 0, r - 1e-7), r, calcite);
  sim.set_gravity(Vec3(0, 0, -g));
  sim.set_time_step(0.5 * sim.stable_time_step().limit);
  sim.set_numerical_damping(0.3);
  sim.run(static_cast<std::uint64_t>(0.05 / sim.time_step()));
  sim.set_numerical_damping(0);
  sim.set_velocity(id, Vec3(v0, 0, 0));
  sim.set_angular_velocity(id, Vec3(0, v0 / r, 0));
  sim.run(static_cast<std::uint64_t>(0.01 / sim.time_step()));  // the moment reaches its cap
  const double v1 = sim.clumps().velocity[id].x(), t1 = sim.time();
  sim.run(static_cast<std::uint64_t>(0.08 / sim.time_step()));
  const double v2 = sim.clumps().velocity[id].x();
  return {(v1 - v2) / (sim.time() - t1), std::abs(v2 - sim.clumps().angular_velocity[id].y() * r)};
}

TEST(SolverRollingResistance, ARollingSphereDeceleratesAtFiveSeventhsOfMuRG) {
  const Rolling with = roll({{"rolling_resistance", {{"coefficient", 0.1}}}});
  const double expected = 5.0 / 7.0 * 0.1 * 9.81;  // 0.7007 m/s2
  EXPECT_NEAR(with.deceleration, expected, 2e-3 * expected);  // measured 5e-5 off
  EXPECT_LT(with.slip, 1e-4);  // it rolls: friction (0.2) holds the contact point
  const Rolling without = roll(nlohmann::json::object());
  EXPECT_LT(std::abs(without.deceleration), 1e-3 * expected);
}

}  // namespace
}  // namespace ballast::dem
