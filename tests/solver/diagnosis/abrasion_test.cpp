// The law modifier "abrasion": a CDM contact pressed into a steel floor, then dragged along it.
// While it slides at speed v, its radius grows by exp(v dt / wear_length) per step (the closed form
// of modifiers/abrasion.h); without the modifier the CDM is rate-independent and keeps its radius.
#include <cmath>

#include <gtest/gtest.h>

#include "ballast/dem/modifiers/abrasion.h"
#include "held_sphere.h"

namespace ballast::dem {
namespace {

struct Dragged {
  double radius_before, radius_after;  // m, of the contact, over the window
  double force_before, force_after;    // N, normal
  double window;                       // s
  bool sliding;
};

// The held sphere of held_sphere.h, moved along x at 10 mm/s; the window starts after 0.1 ms, when
// the contact slides, and lasts 0.05 ms (a yielded contact is so thin that a few percent of wear
// unload it).
Dragged drag(const nlohmann::json& options) {
  testing::HeldSphere h = testing::held_sphere_on_floor("cdm", options);
  Simulation& sim = h.sim;
  sim.run(10);
  sim.set_velocity(h.sphere, Vec3(0.01, 0, 0));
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
