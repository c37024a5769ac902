// The law modifier "abrasion": a CDM contact pressed into a steel floor, then dragged along it.
// While it slides at speed v, its radius grows by exp(v dt / wear_length) per step (the closed form
// of modifiers/abrasion.h); without the modifier the CDM is rate-independent and keeps its radius.
#include <cmath>

#include <gtest/gtest.h>

#include "ballast/dem/modifiers/abrasion.h"
#include "ballast/dem/simulation.h"

namespace ballast::dem {
namespace {

struct Dragged {
  double radius_before, radius_after;  // m, of the contact, over the window
  double force_before, force_after;    // N, normal
  double window;                       // s
  bool sliding;
};

// A calcite sphere (config/paper.json's CDM set) held 20 um into the floor, where it yields, then
// moved along x at 10 mm/s; the window starts after 0.1 ms, when the contact slides, and lasts
// 0.05 ms (a yielded contact is so thin that a few percent of wear unload it).
Dragged drag(const nlohmann::json& options) {
  Simulation sim("cdm", options);
  Material rock{"calcite", 60e9, 0.2, 0.45, 2822.2, 600e6, 0.0154, 0, 0};
  Material steel{"steel", 200e9, 0.28, 0.2, 7833.34, std::nullopt, std::nullopt, 0, 0};
  const auto rock_id = sim.add_material(rock), steel_id = sim.add_material(steel);
  Wall floor;
  floor.material = steel_id;
  floor.group = sim.add_wall_group("floor");
  sim.add_wall(floor);
  BodyMotion held;
  held.dynamic = false;
  const double radius = 5e-3;
  const auto id = sim.add_sphere(Vec3(0, 0, radius - 20e-6), radius, rock_id, held);
  sim.set_time_step(0.5 * sim.stable_time_step().limit);
  sim.run(10);
  sim.set_velocity(id, Vec3(0.01, 0, 0));
  sim.run(static_cast<std::uint64_t>(1e-4 / sim.time_step()));
  Dragged d{};
  d.sliding = sim.wall_pairs().state[0].sliding;
  d.radius_before = sim.wall_pairs().state[0].radius;
  d.force_before = sim.wall_pairs().normal_force[0];
  const std::uint64_t steps = static_cast<std::uint64_t>(5e-5 / sim.time_step());
  sim.run(steps);
  d.window = static_cast<double>(steps) * sim.time_step();
  d.radius_after = sim.wall_pairs().state[0].radius;
  d.force_after = sim.wall_pairs().normal_force[0];
  d.sliding = d.sliding && sim.wall_pairs().state[0].sliding;
  return d;
}

TEST(DiagnosisAbrasion, ASlidingContactsRadiusGrowsWithTheDistanceSlid) {
  const double wear = 1e-3;  // m: 0.5 um slid in the window, so e^5e-4
  const Dragged worn = drag({{"abrasion", {{"wear_length", "1 mm"}}}});
  ASSERT_TRUE(worn.sliding);
  EXPECT_NEAR(worn.radius_after / worn.radius_before, std::exp(0.01 * worn.window / wear), 1e-12);
  EXPECT_GT(worn.force_after, 0);
  EXPECT_LT(worn.force_after, 0.99 * worn.force_before);  // the worn contact carries less
  const Dragged plain = drag(nlohmann::json::object());
  ASSERT_TRUE(plain.sliding);
  EXPECT_EQ(plain.radius_after, plain.radius_before);
  EXPECT_NEAR(plain.force_after, plain.force_before, 1e-9 * plain.force_before);
}

TEST(DiagnosisAbrasion, LeavesStickingAndHertzMindlinContactsAlone) {
  PairConstants cdm;
  cdm.beta = 0.0154;
  ContactState s;
  s.radius = 3e-3;
  const AbrasionParams p{1e-2};
  EXPECT_EQ(worn_radius(cdm, s, 5, 1e-3, p), 3e-3);  // not sliding
  s.sliding = true;
  EXPECT_DOUBLE_EQ(worn_radius(cdm, s, 5, 1e-3, p), 3e-3 * std::exp(0.1));
  EXPECT_EQ(worn_radius(cdm, s, 0, 1e-3, p), 3e-3);             // inside its permanent overlap
  EXPECT_EQ(worn_radius(PairConstants{}, s, 5, 1e-3, p), 3e-3);  // no beta: nothing to wear into
  EXPECT_THROW(parse_abrasion({{"wear_length", "-1 mm"}}, "law.abrasion"), ConfigError);
  EXPECT_THROW(parse_abrasion({{"wear", 1}}, "law.abrasion"), ConfigError);
}

}  // namespace
}  // namespace ballast::dem
