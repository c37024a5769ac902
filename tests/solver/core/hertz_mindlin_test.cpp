// Hertz-Mindlin (YADE's simplified form) on single contacts, against closed forms.
#include "ballast/dem/laws/hertz_mindlin.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace ballast::dem {
namespace {

Material material(double young, double poisson, double friction) {
  Material m;
  m.name.assign(1, 'm');  // GCC 12 warns falsely (-Wrestrict) on assigning a literal here
  m.young = young;
  m.poisson = poisson;
  m.friction = friction;
  m.density = 2822.2;
  return m;
}

ContactInput normal_input(double overlap) {
  ContactInput in;
  in.overlap = overlap;
  in.normal = Vec3::UnitZ();
  in.reduced_mass = 1e-3;
  return in;
}

TEST(SolverHertzMindlin, StaticHertzForcesOfTheResearchNote) {
  // research/dem-engines.md 5.2: two 5 mm spheres, E = 60 GPa, nu = 0.2, so E* = 31.25 GPa and
  // R* = 2.5 mm; 50 N, 200 N and 1000 N give overlaps 8.32, 20.97 and 61.3 um (3 digits quoted).
  const Material m = material(60e9, 0.2, 0.45);
  const PairConstants c = HertzMindlin::combine(m, m, 2.5e-3, {});
  EXPECT_NEAR(c.e_star, 31.25e9, 1.0);
  const double overlaps[] = {8.32e-6, 20.97e-6, 61.3e-6}, forces[] = {50, 200, 1000};
  for (int k = 0; k < 3; ++k) {
    ContactState s;
    const ContactOutput out = HertzMindlin::evaluate(c, normal_input(overlaps[k]), s, {});
    EXPECT_NEAR(out.normal_force, forces[k], 2e-3 * forces[k]) << overlaps[k];
  }
}

TEST(SolverHertzMindlin, PaperHmSetForcesOfTheResearchNote) {
  // research/contact-laws.md 2.7(b): the HM set (E = 150 GPa, nu = 0.2) on two r = 7 mm spheres
  // gives 194.88 / 551.20 / 2178.8 / 6162.6 N at 10 / 20 / 50 / 100 um.
  const Material m = material(150e9, 0.2, 0.45);
  const PairConstants c = HertzMindlin::combine(m, m, 3.5e-3, {});
  const double overlaps[] = {10e-6, 20e-6, 50e-6, 100e-6}, forces[] = {194.88, 551.20, 2178.8, 6162.6};
  for (int k = 0; k < 4; ++k) {
    ContactState s;
    const ContactOutput out = HertzMindlin::evaluate(c, normal_input(overlaps[k]), s, {});
    EXPECT_NEAR(out.normal_force, forces[k], 5e-5 * forces[k]) << overlaps[k];
    // Tangent normal stiffness dF/d(delta) = 1.5 F / delta.
    EXPECT_NEAR(out.kn, 1.5 * out.normal_force / overlaps[k], 1e-9 * out.kn);
  }
}

TEST(SolverHertzMindlin, ShearStiffnessOfEqualMaterialsIsMindlins) {
  // For equal materials YADE's 4 sqrt(R) G/(2 - nu) sqrt(delta) equals 8 G* sqrt(R delta) with
  // 1/G* = 2 (2 - nu)/G (contact-laws.md 1.4).
  const Material m = material(60e9, 0.2, 0.45);
  const PairConstants c = HertzMindlin::combine(m, m, 3.5e-3, {});
  ContactState s;
  const ContactOutput out = HertzMindlin::evaluate(c, normal_input(4e-6), s, {});
  EXPECT_NEAR(out.ks, 8.0 * c.g_star * std::sqrt(3.5e-3 * 4e-6), 1e-9 * out.ks);
}

TEST(SolverHertzMindlin, ShearSpringIsIncrementalAndCappedByCoulomb) {
  const Material m = material(60e9, 0.2, 0.3);
  const PairConstants c = HertzMindlin::combine(m, m, 3.5e-3, {});
  ContactState s;
  ContactInput in = normal_input(5e-6);
  in.shear_increment = Vec3(1e-8, 0, 0);
  ContactOutput out = HertzMindlin::evaluate(c, in, s, {});
  // -ks du: the force on body 2 opposes its tangential displacement.
  EXPECT_NEAR(out.shear_force.x(), -out.ks * 1e-8, 1e-12 * out.ks);
  EXPECT_FALSE(s.sliding);
  out = HertzMindlin::evaluate(c, in, s, {});
  EXPECT_NEAR(out.shear_force.x(), -2.0 * out.ks * 1e-8, 1e-12 * out.ks);
  in.shear_increment = Vec3(1e-4, 0, 0);  // far beyond the elastic limit
  out = HertzMindlin::evaluate(c, in, s, {});
  EXPECT_TRUE(s.sliding);
  EXPECT_NEAR(out.shear_force.norm(), 0.3 * out.normal_force, 1e-12 * out.normal_force);
  EXPECT_NEAR(s.shear_force.norm(), 0.3 * out.normal_force, 1e-12 * out.normal_force);
}

TEST(SolverHertzMindlin, MixedPairUsesMindlinsShearModulusAndTheSmallerFriction) {
  // E* from both materials (contact-laws.md 1.2); the shear coefficient 8 G* sqrt(R) with Mindlin's
  // 1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b, which is what YADE 2023.02a does (found by the YADE
  // oracle, tests/solver/laws/README.md); mu = min.
  const Material calcite = material(60e9, 0.2, 0.45), steel = material(200e9, 0.28, 0.2);
  const PairConstants c = HertzMindlin::combine(calcite, steel, 7e-3, {});
  EXPECT_NEAR(c.e_star, 48.5248e9, 1e5);  // contact-laws.md 2.7(c)
  EXPECT_NEAR(c.g_star, 10.6365e9, 1e5);  // contact-laws.md 2.7(c)
  const double g_star = 1.0 / ((2 - 0.2) / 25e9 + (2 - 0.28) / (200e9 / 2.56));
  EXPECT_NEAR(c.kso, 8.0 * g_star * std::sqrt(7e-3), 1e-12 * c.kso);
  EXPECT_DOUBLE_EQ(c.mu0, 0.2);
}

TEST(SolverHertzMindlin, BetanDampingIsAFractionOfCritical) {
  const Material m = material(60e9, 0.2, 0.45);
  const auto p = HertzMindlin::parse(nlohmann::json{{"betan", 0.3}}, "law");
  EXPECT_DOUBLE_EQ(p.betas, 0.3);  // YADE: betas defaults to betan
  const PairConstants c = HertzMindlin::combine(m, m, 3.5e-3, p);
  ContactState s;
  ContactInput in = normal_input(5e-6);
  in.normal_velocity = -0.1;  // approaching
  const ContactOutput out = HertzMindlin::evaluate(c, in, s, p);
  const double elastic = c.kno * std::pow(5e-6, 1.5);
  EXPECT_NEAR(out.normal_force, elastic + 0.3 * 2.0 * std::sqrt(1e-3 * out.kn) * 0.1, 1e-9 * elastic);
  in.normal_velocity = 100.0;  // separating fast: no attraction
  EXPECT_EQ(HertzMindlin::evaluate(c, in, s, p).normal_force, 0.0);
}

TEST(SolverHertzMindlin, RestitutionGivesTsujiCoefficient) {
  // YADE: alpha = -2 sqrt(5/6) ln(en)/sqrt(ln^2 en + pi^2) sqrt(2 E* sqrt(R)).
  const Material m = material(60e9, 0.2, 0.45);
  const auto p = HertzMindlin::parse(nlohmann::json{{"en", 0.5}}, "law");
  const PairConstants c = HertzMindlin::combine(m, m, 3.5e-3, p);
  const double le = std::log(0.5);
  EXPECT_NEAR(c.damping_n,
              -2.0 * std::sqrt(5.0 / 6.0) * le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi) *
                  std::sqrt(2.0 * c.e_star * std::sqrt(3.5e-3)),
              1e-9 * c.damping_n);
}

TEST(SolverHertzMindlin, OptionsAreValidated) {
  EXPECT_THROW(HertzMindlin::parse(nlohmann::json{{"en", 0.5}, {"betan", 0.1}}, "law"), ConfigError);
  EXPECT_THROW(HertzMindlin::parse(nlohmann::json{{"betan", 1.5}}, "law"), ConfigError);
  EXPECT_THROW(HertzMindlin::parse(nlohmann::json{{"en", 0.0}}, "law"), ConfigError);
  EXPECT_THROW(HertzMindlin::parse(nlohmann::json{{"damping", 0.1}}, "law"), ConfigError);
  EXPECT_NO_THROW(HertzMindlin::parse(nlohmann::json{{"law", "hertz_mindlin"}}, "law"));
}

}  // namespace
}  // namespace ballast::dem
