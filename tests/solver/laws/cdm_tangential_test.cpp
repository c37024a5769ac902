// The CDM's tangential side (shared/research/contact-laws.md §2.3 steps 7-9, §2.5, §3): the
// incremental Mindlin spring on the damaged contact, the Coulomb cap, the stress-dependent friction
// and the history kept through the zero-force range.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ballast/dem/laws/cdm.h"

namespace ballast::dem {
namespace {

constexpr double um = 1e-6, pi = std::numbers::pi;

Material calcite(double c1 = 0, double c2 = 0) {
  Material m;
  m.name = "calcite";
  m.young = 60e9;
  m.poisson = 0.2;
  m.friction = 0.45;
  m.density = 2822.2;
  m.sigma_max = 600e6;
  m.beta = 0.0154;
  m.c1 = c1;
  m.c2 = c2;
  return m;
}

struct Contact {
  PairConstants c;
  ContactState s;
  ContactOutput out;
  const ContactOutput& step(double overlap, const Vec3& shear_increment = Vec3::Zero()) {
    ContactInput in;
    in.overlap = overlap;
    in.normal = Vec3::UnitZ();
    in.shear_increment = shear_increment;
    out = ConicalDamage::evaluate(c, in, s, {});
    s.normal = in.normal;
    return out;
  }
};

Contact calcite_pair(double c1 = 0, double c2 = 0) {
  return Contact{ConicalDamage::combine(calcite(c1, c2), calcite(c1, c2), 3.5e-3, {}), {}, {}};
}

TEST(CdmTangential, ElasticSpringUsesTheDamagedContactRadius) {
  Contact k = calcite_pair();
  k.step(20 * um);  // yielded: R = 4.531 mm, delta_e = 4.121 um
  const double radius = k.s.radius, elastic = k.out.normal_force / k.out.kn;
  const Vec3 du(0.01 * um, 0, 0);
  k.step(20 * um, du);
  // §2.5: ks = 8 G* sqrt(R delta_e); Fs = -ks du, opposing the motion of body 2
  const double ks = 8 * k.c.g_star * std::sqrt(radius * elastic);
  EXPECT_NEAR(k.out.ks, ks, 1e-9 * ks);
  EXPECT_NEAR(k.out.shear_force.x(), -ks * du.x(), 1e-9 * ks * du.x());
  EXPECT_FALSE(k.s.sliding);
  k.step(20 * um, du);  // incremental: a second increment adds with the current stiffness
  EXPECT_NEAR(k.out.shear_force.x(), -2 * ks * du.x(), 1e-9 * ks * du.x());
}

TEST(CdmTangential, CoulombCapKeepsDirectionAndFlagsSliding) {
  Contact k = calcite_pair();
  k.step(20 * um);
  const Vec3 du(1 * um, 2 * um, 0);  // far past the cap in one step
  k.step(20 * um, du);
  EXPECT_TRUE(k.s.sliding);
  EXPECT_NEAR(k.out.shear_force.norm(), 0.45 * k.out.normal_force, 1e-12 * k.out.normal_force);
  EXPECT_NEAR(k.out.shear_force.normalized().dot(-du.normalized()), 1.0, 1e-12);
  EXPECT_EQ(k.s.shear_force, k.out.shear_force);  // the stored elastic force is the capped one
  k.step(20 * um, -0.01 * du);                     // reversing leaves the cap
  EXPECT_FALSE(k.s.sliding);
}

TEST(CdmTangential, StoredShearIsRotatedWithTheContactFrame) {
  Contact k = calcite_pair();
  k.step(20 * um);
  k.step(20 * um, Vec3(0.01 * um, 0, 0));
  const Vec3 before = k.s.shear_force;
  ContactInput in;
  in.overlap = 20 * um;
  in.normal = Vec3(0, std::sin(1e-3), std::cos(1e-3));
  in.tilt_axis = Vec3::UnitZ().cross(in.normal);
  in.twist_axis = Vec3(0, 0, 2e-4);
  k.out = ConicalDamage::evaluate(k.c, in, k.s, {});
  EXPECT_EQ(k.out.shear_force, rotate_into_new_frame(before, in));  // no increment: rotation only
}

TEST(CdmTangential, ZeroForceRangeKeepsShearHistoryAndFlags) {
  Contact k = calcite_pair();
  k.step(30 * um);
  k.step(31 * um, Vec3(5 * um, 0, 0));  // loading further while shearing past the cap
  ASSERT_TRUE(k.s.yielding);
  ASSERT_TRUE(k.s.sliding);
  const Vec3 stored = k.s.shear_force;
  const double mu = k.s.mu;
  k.step(10 * um, Vec3(3 * um, 0, 0));  // inside the permanent overlap (~24 um)
  EXPECT_EQ(k.out.normal_force, 0.0);
  EXPECT_EQ(k.out.shear_force, Vec3::Zero());
  EXPECT_EQ(k.out.ks, 0.0);
  // YADE returns before touching them: not reset, not rotated, not incremented
  EXPECT_EQ(k.s.shear_force, stored);
  EXPECT_TRUE(k.s.yielding);
  EXPECT_TRUE(k.s.sliding);
  EXPECT_EQ(k.s.mu, mu);
}

TEST(CdmFriction, ConstantWithoutC1C2) {
  Contact k = calcite_pair();
  for (double d : {1 * um, 3 * um, 20 * um}) {
    k.step(d);
    EXPECT_EQ(k.s.mu, 0.45);
  }
}

TEST(CdmFriction, StressDependentOnTheMeanContactPressure) {
  const double c1 = 0.5, c2 = 5e-9;
  Contact k = calcite_pair(c1, c2);
  k.step(1 * um);  // elastic: p_m = F/(pi R0 delta) = (4/(3 pi)) E* sqrt(delta/R0)
  const double pm = 4.0 / (3.0 * pi) * k.c.e_star * std::sqrt(1 * um / k.c.r0);
  EXPECT_NEAR(k.s.mu, 0.45 + c1 / (1 + c2 * pm), 1e-12);
  k.step(50 * um);  // yielding: p_m = (2/3) sigma_max = 400 MPa, the lowest friction reachable
  EXPECT_NEAR(k.s.mu, 0.45 + c1 / (1 + c2 * 400e6), 1e-9);
  EXPECT_NEAR(stress_dependent_friction(0.45, c1, c2, 0.0), 0.95, 1e-15);  // mu0 + c1 at zero pressure
  const double cap = k.s.mu * k.out.normal_force;
  k.step(50 * um, Vec3(0, 10 * um, 0));
  EXPECT_TRUE(k.s.sliding);
  EXPECT_NEAR(k.out.shear_force.norm(), cap, 1e-9 * cap);
}

TEST(CdmFriction, ConstantAgainstAPlainMaterial) {
  Material steel;
  steel.name = "steel";
  steel.young = 200e9;
  steel.poisson = 0.28;
  steel.friction = 0.2;
  Contact k{ConicalDamage::combine(steel, calcite(0.5, 5e-9), 7e-3, {}), {}, {}};
  for (double d : {1 * um, 20 * um}) {
    k.step(d);
    EXPECT_EQ(k.s.mu, 0.2);  // YADE sets c1 = c2 = 0 for a FrictMat-FrictMatCDM pair
  }
}

}  // namespace
}  // namespace ballast::dem
