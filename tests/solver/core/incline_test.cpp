// A clump on an inclined steel plane stays put while tan(angle) < mu and slides once it exceeds mu,
// with the acceleration g (sin a - mu cos a) of Coulomb friction. mu = min(0.45, 0.2) = 0.2
// (calcite on steel, config/paper.json; YADE takes the smaller friction).
#include <cmath>

#include <gtest/gtest.h>

#include "scenes.h"

namespace ballast::dem {
namespace {

struct Slope {
  double drift_after_ramp;  // m, along the slope, over the observation window
  double acceleration;      // m/s2, along the slope, fitted over the window
};

// Settles the clump on the plane z = 0, then turns gravity slowly (so that no elastic wave
// overshoots the friction limit) to the angle, then watches for 0.2 s.
Slope on_slope(double angle) {
  Simulation sim("hertz_mindlin");
  const auto calcite = sim.add_material(testing::calcite());
  const auto steel = sim.add_material(testing::steel());
  const auto floor = sim.add_wall_group("plane");
  sim.add_wall(Wall{.material = steel, .group = floor});
  const auto centres = testing::paper_clump_centres();
  std::array<Vec3, 3> world;
  for (int m = 0; m < 3; ++m) world[m] = centres[m] + Vec3(0, 0, 7.05e-3);
  const auto id = sim.add_clump(world, testing::paper_clump_radii, calcite);
  sim.set_time_step(2e-6);
  const double g = 9.81;
  sim.set_gravity(Vec3(0, 0, -g));
  sim.set_numerical_damping(0.3);
  sim.run(100000);  // 0.2 s: comes to rest on its three spheres
  EXPECT_EQ(sim.contact_statistics().contacts, 3u);
  sim.set_numerical_damping(0.0);
  const int ramp = 50000;  // 0.1 s
  for (int k = 1; k <= ramp; ++k) {
    const double a = angle * k / ramp;
    sim.set_gravity(g * Vec3(std::sin(a), 0, -std::cos(a)));
    sim.step();
  }
  const Vec3 x0 = sim.clumps().position[id];
  const double v0 = sim.clumps().velocity[id].x();
  const int window = 100000;  // 0.2 s
  sim.run(window);
  const double t = window * sim.time_step();
  return {sim.clumps().position[id].x() - x0.x(), (sim.clumps().velocity[id].x() - v0) / t};
}

TEST(SolverIncline, StaysBelowTheFrictionAngle) {
  const Slope s = on_slope(std::atan(0.9 * 0.2));
  EXPECT_LT(std::abs(s.drift_after_ramp), 1e-6);  // m in 0.2 s: only elastic creep, no sliding
  EXPECT_LT(std::abs(s.acceleration), 1e-3);
}

TEST(SolverIncline, SlidesAboveTheFrictionAngleAtTheCoulombAcceleration) {
  const double angle = std::atan(1.1 * 0.2);
  const Slope s = on_slope(angle);
  const double expected = 9.81 * (std::sin(angle) - 0.2 * std::cos(angle));
  EXPECT_GT(s.drift_after_ramp, 1e-3);
  EXPECT_NEAR(s.acceleration, expected, 0.03 * expected);
}

}  // namespace
}  // namespace ballast::dem
