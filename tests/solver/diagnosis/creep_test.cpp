// The "cdm_creep" law: its closed form, and a held contact relaxing in the engine.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "ballast/dem/mechanisms/creeping_damage.h"
#include "ballast/dem/simulation.h"

namespace ballast::dem {
namespace {

TEST(DiagnosisCreep, RadiusGrowsAtTheRateOfTheClosedForm) {
  PairConstants c;
  c.e_star = 31.25e9;  // Calcite pair (E 60 GPa, nu 0.2)
  c.sigma_max = 600e6;
  const double r = 3.5e-3, h = std::pow(std::numbers::pi * c.sigma_max / (2 * c.e_star), 2);
  // On the yield surface delta_e = h R, p0 = sigma_max: dR/dt = R / creep_time.
  const double at_yield = 4.0 / 3.0 * c.e_star * std::sqrt(r) * std::pow(h * r, 1.5);
  const CreepParams p{0.5, 10};
  EXPECT_NEAR(crept_radius(c, r, at_yield, 1e-3, p), r * std::exp(1e-3 / 0.5), 1e-12 * r);
  // At a quarter of delta_e the Hertz pressure is half: the rate falls by 2^10.
  const double quarter = 4.0 / 3.0 * c.e_star * std::sqrt(r) * std::pow(h * r / 4, 1.5);
  EXPECT_NEAR(crept_radius(c, r, quarter, 1e-3, p), r * std::exp(1e-3 / 0.5 / 1024), 1e-12 * r);
  PairConstants elastic = c;
  elastic.sigma_max = 0;  // a plain pair does not creep
  EXPECT_EQ(crept_radius(elastic, r, at_yield, 1, p), r);
}

// A sphere held (not dynamic) in a fixed overlap with the floor.
double floor_force_after(const std::string& law, const nlohmann::json& options, double seconds) {
  Simulation sim(law, options);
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
  sim.add_sphere(Vec3(0, 0, radius - 20e-6), radius, rock_id, held);
  sim.set_time_step(0.5 * sim.stable_time_step().limit);
  sim.run(static_cast<std::uint64_t>(std::ceil(seconds / sim.time_step())));
  return sim.wall_group(floor.group).force.norm();
}

TEST(DiagnosisCreep, AHeldYieldedContactRelaxesOnlyWithCreep) {
  const double plain_early = floor_force_after("cdm", nlohmann::json::object(), 1e-5);
  const double plain_late = floor_force_after("cdm", nlohmann::json::object(), 2e-3);
  const double creep_late = floor_force_after("cdm_creep", {{"creep_time", 1e-3}}, 2e-3);
  EXPECT_GT(plain_early, 0);
  EXPECT_NEAR(plain_late, plain_early, 1e-9 * plain_early);  // the CDM is rate-independent
  // Two creep times at the strength: the contact's force drops far below the CDM's (its radius
  // grows, the permanent overlap eats the elastic one); how far follows from the closed form above,
  // here it is enough that it is well under 90 %.
  EXPECT_LT(creep_late, 0.9 * plain_late);
  EXPECT_GT(creep_late, 0);
}

}  // namespace
}  // namespace ballast::dem
