// The "cdm_creep" law: its closed form, and a held contact relaxing in the engine.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "ballast/dem/mechanisms/creeping_damage.h"
#include "held_sphere.h"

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
  // An exponent that is not a whole number: half the pressure, 2^-2.5 of the rate.
  EXPECT_NEAR(crept_radius(c, r, quarter, 1e-3, CreepParams{0.5, 2.5}), r * std::exp(1e-3 / 0.5 / std::pow(2, 2.5)),
              1e-12 * r);
  // At 1e-12 of the yield force p0 is 1e-4 of sigma_max (F ~ p0^3), so the growth, 2e-3 * 1e-40,
  // rounds away against 1: the radius keeps its bits.
  EXPECT_EQ(crept_radius(c, r, at_yield * 1e-12, 1e-3, p), r);
  PairConstants elastic = c;
  elastic.sigma_max = 0;  // a plain pair does not creep
  EXPECT_EQ(crept_radius(elastic, r, at_yield, 1, p), r);
}

// The held sphere of held_sphere.h: its contact's overlap stays fixed.
double floor_force_after(const std::string& law, const nlohmann::json& options, double seconds) {
  testing::HeldSphere h = testing::held_sphere_on_floor(law, options);
  h.sim.run(static_cast<std::uint64_t>(std::ceil(seconds / h.sim.time_step())));
  return h.sim.wall_group(h.floor).force.norm();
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
