// YADE's own regression check of the CDM (scripts/checks-and-tests/checks/checkHertzExtended.py,
// shared/research/contact-laws.md §2.7 a) and the collision of its single-contact example (§2.7 e),
// rebuilt here from the set-up alone: a free sphere (r = 0.1 m, E = 1e10 Pa, rho = 3000) starts
// touching a fixed sphere or a Hertzian wall and moves towards it at 0.05 m/s, no gravity, no damping,
// dt = 0.8 r/sqrt(E/rho), leap-frog.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ballast/dem/laws/cdm.h"
#include "yade_oracle.h"

namespace ballast::dem::oracle {
namespace {

constexpr double r = 0.1, young = 1e10, density = 3000;

Case collision(bool wall, int steps) {
  Case c;
  c.name = wall ? "check_wall" : "check_sphere";
  c.partner = wall ? "wall" : "sphere";
  c.hertzian = true;
  c.prescribed = false;
  c.dt = 0.8 * r / std::sqrt(young / density);
  Body moving{true, r, Vec3(0, 0, -r), 4.0 / 3.0 * std::numbers::pi * r * r * r * density, true, "check"};
  Body fixed{true, r, Vec3(0, 0, r), 0, false, "check"};
  if (wall) {
    fixed = Body{false, 0, Vec3::Zero(), 0, false, "check", 2, 0};
    c.bodies = {fixed, moving};  // YADE puts the wall first
  } else {
    c.bodies = {moving, fixed};
  }
  c.rows.resize(steps);
  c.rows.front().v[wall ? 1 : 0] = Vec3(0, 0, 0.05);
  return c;
}

double peak_pressure(const PairConstants& e, const Replayed& s) {
  const double elastic = s.out.normal_force / s.out.kn;
  return 2 * e.e_star / std::numbers::pi * std::sqrt(elastic / s.state.radius);
}

TEST(CdmYadeRegression, TimeStepIsYadesPWaveStep) {
  // §2.7(a): dt = 0.8 r/sqrt(E/rho) = 4.38178e-5 s
  EXPECT_NEAR(collision(false, 1).dt, 4.38178e-5, 0.5e-10);
}

// checkHertzExtended.py reads step 39 and allows 1e-5 relative on each value.
void expect_check_values(bool wall, double overlap, double force, double radius) {
  const Suite& suite = data_suite();  // for the "check" material only
  const Case c = collision(wall, 40);
  const std::vector<Replayed> run = replay<ConicalDamage>(suite, c, {});
  const Replayed& last = run.back();
  ASSERT_TRUE(last.real);
  const Material& m = suite.materials.at("check");
  const PairConstants pc = ConicalDamage::combine(m, m, last.geometry.equivalent_radius(), {});
  constexpr double tol = 1e-5;
  EXPECT_NEAR(last.geometry.input.overlap, overlap, tol * overlap);
  EXPECT_NEAR(last.out.normal_force, force, tol * force);
  EXPECT_NEAR(last.state.radius, radius, tol * radius);
  EXPECT_NEAR(peak_pressure(pc, last), 6e7, tol * 6e7);
  EXPECT_TRUE(last.state.yielding);
}

TEST(CdmYadeRegression, SphereSphereAt40Steps) {
  // checkHertzExtended.py: 7.43693e-05 m, 168.4617 N, R = 0.0639842 m, p0 = 6e7 Pa
  expect_check_values(false, 7.43693e-05, 168.4617, 0.0639842);
}

TEST(CdmYadeRegression, SphereWallAt40Steps) {
  // checkHertzExtended.py (wall and facet): 5.61227e-05 m, 459.1828 N, R = 0.1056368 m, p0 = 6e7 Pa
  expect_check_values(true, 5.61227e-05, 459.1828, 0.1056368);
}

TEST(CdmYadeRegression, WholeSphereSphereCollision) {
  // §2.7(e), 300 steps: yield from step 8; peak 219.40 N at step 87 (overlap 111.84 um); the force
  // vanishes at step 132; final R = 0.073019 m, delta_p = 87.93 um; rebound 0.01827 m/s.
  const Case c = collision(false, 300);
  const std::vector<Replayed> run = replay<ConicalDamage>(data_suite(), c, {});
  int first_yield = -1, peak_step = 0, vanishes = -1, last_contact = 0;
  for (int k = 0; k < 300; ++k) {
    const Replayed& s = run[k];
    if (s.real) last_contact = k;
    if (first_yield < 0 && s.state.yielding) first_yield = k;
    if (s.out.normal_force > run[peak_step].out.normal_force) peak_step = k;
    if (vanishes < 0 && k > peak_step && k > 0 && s.out.normal_force == 0) vanishes = k;
  }
  EXPECT_EQ(first_yield, 8);
  EXPECT_EQ(peak_step, 87);
  EXPECT_NEAR(run[peak_step].out.normal_force, 219.40, 0.005);
  EXPECT_NEAR(run[peak_step].geometry.input.overlap, 111.84e-6, 0.005e-6);
  EXPECT_EQ(vanishes, 132);
  const ContactState& damaged = run[last_contact].state;  // after separation the history is gone
  const double r0 = r / 2, beta = data_suite().materials.at("check").beta.value();
  EXPECT_NEAR(damaged.radius, 0.073019, 0.5e-6);
  EXPECT_NEAR((damaged.radius - r0) * beta, 87.93e-6, 0.005e-6);
  EXPECT_NEAR(run.back().v[0].z(), -0.01827, 0.000005);  // bounced back, away from the fixed sphere
}

}  // namespace
}  // namespace ballast::dem::oracle
