// A plate on a tilt seat (control/tilt_seat.h) resting on two held spheres of unequal height turns
// until the seat's spring balances the moment of the two Hertz forces:
//   theta / c = a (F_left - F_right),  F = (4/3) E* sqrt(r) delta^1.5,
//   delta_left = delta0 - a theta,  delta_right = delta0 - e + a theta,
// solved here by bisection (small angles: the neglected terms are of order theta^2).
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "ballast/dem/control/tilt_seat.h"
#include "ballast/dem/simulation.h"
#include "test_materials.h"

namespace ballast::dem {
namespace {

constexpr double r = 5e-3, a = 0.03, e = 5e-6, delta0 = 20e-6, compliance = 1e-5;

struct TwoSupports {
  Simulation sim{"hertz_mindlin"};
  std::uint32_t plate = 0;

  explicit TwoSupports(bool seated = true) {
    const auto calcite = sim.add_material(testing::calcite());
    const auto steel = sim.add_material(testing::steel());
    BodyMotion held;
    held.dynamic = false;
    sim.add_sphere(Vec3(-a, 0, 0), r, calcite, held);
    sim.add_sphere(Vec3(a, 0, -e), r, calcite, held);
    plate = sim.add_wall_group("plate");
    Wall w;
    w.centre = Vec3(0, 0, r - delta0);
    w.normal = -Vec3::UnitZ();
    w.half_u = w.half_v = 0.05;
    w.material = steel;
    w.group = plate;
    sim.add_wall(w);
    if (seated) sim.set_tilt_seat(plate, TiltSeat{.pivot = w.centre, .axis = -Vec3::UnitZ(), .compliance = compliance});
    sim.set_time_step(0.5 * sim.stable_time_step().limit);
  }
  double tilt() const { return tilt_of(sim.wall_group(plate)).y(); }
};

double expected_tilt() {
  const double e_star = 1.0 / ((1 - 0.2 * 0.2) / 60e9 + (1 - 0.28 * 0.28) / 200e9);  // calcite on steel
  const double kno = 4.0 / 3.0 * e_star * std::sqrt(r);
  const auto imbalance = [&](double theta) {
    return a * (kno * std::pow(delta0 - a * theta, 1.5) - kno * std::pow(delta0 - e + a * theta, 1.5)) -
           theta / compliance;
  };
  double lo = 0, hi = e / (2 * a);  // the moment vanishes before the plate is level with both
  for (int k = 0; k < 200; ++k) (imbalance(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

TEST(SolverTiltSeat, APlateTurnsUntilTheSeatBalancesTheMomentOfItsSupports) {
  TwoSupports s;
  s.sim.run(3000);
  const double theta = expected_tilt();  // 2.84e-5 rad: the plate 0.85 um lower at the right sphere
  EXPECT_GT(theta, 1e-5);
  EXPECT_NEAR(s.tilt(), theta, 2e-4 * theta);  // measured 2.2e-5 off
  EXPECT_NEAR(s.sim.wall_group(s.plate).moment.y(), theta / compliance, 2e-3 * theta / compliance);
  // Without a seat the plate stays level (the group reports no moment: nothing turns it).
  TwoSupports level(false);
  level.sim.run(3000);
  EXPECT_EQ(level.sim.wall_group(level.plate).orientation.coeffs(), GroupTurn::Identity().coeffs());
  EXPECT_GT(level.sim.wall_pairs().normal_force[0], 1.2 * level.sim.wall_pairs().normal_force[1]);
}

TEST(SolverTiltSeat, RefusesAnUnboundedGroupAndABadSeat) {
  Simulation sim("hertz_mindlin");
  sim.add_material(testing::steel());
  const auto floor = sim.add_wall_group("floor");
  sim.add_wall(Wall{.group = floor});
  EXPECT_THROW(sim.set_tilt_seat(floor, TiltSeat{.compliance = 1e-5}), std::invalid_argument);
  TwoSupports s;
  EXPECT_THROW(s.sim.set_tilt_seat(s.plate, TiltSeat{.compliance = 0}), std::invalid_argument);
  EXPECT_THROW(s.sim.set_tilt_seat(s.plate, TiltSeat{.compliance = 1e-5, .gain = 0.7}), std::invalid_argument);
}

TEST(SolverTiltSeat, ATurningPlateRestartsBitForBit) {
  TwoSupports straight, resumed;
  straight.sim.run(40);
  resumed.sim.run(20);
  const auto file = std::filesystem::temp_directory_path() / "ballast_tilt_seat_test.h5";
  resumed.sim.save_snapshot(file);
  Simulation loaded = Simulation::load_snapshot(file);
  std::filesystem::remove(file);
  loaded.run(20);
  const WallGroup &a1 = straight.sim.wall_group(straight.plate), &a2 = loaded.wall_group(straight.plate);
  EXPECT_GT(std::abs(tilt_of(a1).y()), 0);
  EXPECT_EQ(a1.orientation.coeffs(), a2.orientation.coeffs());
  EXPECT_EQ(a1.angular_velocity, a2.angular_velocity);
  EXPECT_EQ(straight.sim.wall_pairs().force[0], loaded.wall_pairs().force[0]);
}

}  // namespace
}  // namespace ballast::dem
