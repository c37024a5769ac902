// Walls: group forces, finite extents and the time-step limit.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "scenes.h"

namespace ballast::dem {
namespace {

TEST(SolverWalls, SphereAtRestLoadsTheFloorWithItsWeight) {
  Simulation sim("hertz_mindlin");
  const auto calcite = sim.add_material(testing::calcite());
  const auto steel = sim.add_material(testing::steel());
  const auto floor = sim.add_wall_group("floor");
  sim.add_wall(Wall{.material = steel, .group = floor});
  const auto id = sim.add_sphere(Vec3(0, 0, 0.0071), 0.007, calcite);
  sim.set_gravity(Vec3(0, 0, -9.81));
  sim.set_numerical_damping(0.4);
  sim.set_time_step(2e-6);
  sim.run(50000);
  const double weight = sim.clumps().mass[id] * 9.81;
  // The spheres push the floor down with their weight (force on the group, N).
  EXPECT_NEAR(sim.wall_group(floor).force.z(), -weight, 1e-6 * weight);
  EXPECT_EQ(sim.wall_group(floor).contacts, 1u);
  // Hertz with R* = r (hertzian wall): delta = (W / (4/3 E* sqrt(r)))^(2/3).
  const double e_star = 1.0 / ((1 - 0.04) / 60e9 + (1 - 0.28 * 0.28) / 200e9);
  const double delta = std::pow(weight / (4.0 / 3.0 * e_star * std::sqrt(0.007)), 2.0 / 3.0);
  EXPECT_NEAR(0.007 - sim.clumps().position[id].z(), delta, 1e-3 * delta);
}

TEST(SolverWalls, BeyondItsEdgeAFiniteWallPushesAlongTheEdgeNormal) {
  // A square plate of half side 10 mm at z = 0; a sphere centred 1 mm beyond the edge x = 10 mm
  // and 1 mm above the plane touches only the edge, so it is pushed along (1, 0, 1)/sqrt(2).
  Simulation sim("hertz_mindlin");
  const auto calcite = sim.add_material(testing::calcite());
  const auto plate = sim.add_wall_group("plate");
  sim.add_wall(Wall{.half_u = 0.01, .half_v = 0.01, .material = calcite, .group = plate});
  const double r = 0.0015;
  sim.add_sphere(Vec3(0.011, 0, 0.001), r, calcite);
  sim.set_time_step(1e-7);
  sim.step();
  ASSERT_EQ(sim.wall_pairs().size(), 1u);
  const Vec3 n = sim.wall_pairs().state[0].normal;
  EXPECT_NEAR(n.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(n.z(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(sim.wall_pairs().normal_force[0] > 0, true, 0);
  // A sphere on the far side of the plate's plane, inside its extent, does not see the one-sided face.
  Simulation behind("hertz_mindlin");
  const auto m = behind.add_material(testing::calcite());
  const auto g = behind.add_wall_group("plate");
  behind.add_wall(Wall{.material = m, .group = g});
  behind.add_sphere(Vec3(0, 0, -0.002), 0.0015, m);
  behind.set_time_step(1e-7);
  behind.step();
  EXPECT_EQ(behind.contact_statistics().contacts, 0u);
}

TEST(SolverWalls, GroupsMoveWithTheirVelocity) {
  Simulation sim("hertz_mindlin");
  const auto steel = sim.add_material(testing::steel());
  const auto plate = sim.add_wall_group("plate");
  sim.add_wall(Wall{.centre = Vec3(0, 0, 0.1), .normal = -Vec3::UnitZ(), .v = -Vec3::UnitY(), .material = steel,
                    .group = plate});
  sim.wall_group(plate).velocity = Vec3(0, 0, -0.05);
  sim.set_time_step(1e-5);
  sim.run(1000);
  EXPECT_NEAR(sim.wall_group(plate).displacement.z(), -0.05 * 1e-2, 1e-15);
}

TEST(SolverTimeStep, RefusesAStepAboveTheRayleighLimitAndSaysTheLimit) {
  // research/dem-engines.md 6.1: r = 5 mm, rho = 2822 kg/m3, E = 60 GPa, nu = 0.2: T_R = 5.80 us.
  Simulation sim("hertz_mindlin");
  Material m = testing::calcite();
  m.density = 2822;
  const auto id = sim.add_material(m);
  sim.add_sphere(Vec3::Zero(), 0.005, id);
  sim.add_sphere(Vec3(0.1, 0, 0), 0.007, id);
  EXPECT_NEAR(sim.stable_time_step().limit, 5.80e-6, 0.005e-6);
  EXPECT_EQ(sim.stable_time_step().sphere, 0u);
  EXPECT_NO_THROW(sim.set_time_step(0.5 * 5.8e-6));
  try {
    sim.set_time_step(6e-6);
    FAIL() << "a step above the limit was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("5.80"), std::string::npos) << what;
    EXPECT_NE(what.find("Rayleigh"), std::string::npos) << what;
  }
  EXPECT_THROW(sim.set_time_step(0), std::invalid_argument);
  EXPECT_THROW(sim.set_time_step(-1e-6), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::dem
