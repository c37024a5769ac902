// Chung & Ooi (2011) benchmark tests 1-4 with the parameters of research/dem-engines.md 5.1.
// Expected values are Hertz theory (closed forms below) and rigid-body impact theory; the note's
// tabulated numbers are checked as well where it quotes them.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "ballast/dem/simulation.h"
#include "test_materials.h"

namespace ballast::dem {
namespace {

using testing::make_material;

struct Impact {
  double max_overlap = 0, max_force = 0, duration = 0;
  Vec3 velocity_after = Vec3::Zero(), spin_after = Vec3::Zero();
};

struct Hertz {
  double overlap, force, duration;
};

// Hertz impact: delta_max = (15 m v^2 / (16 E* sqrt R))^(2/5), F = 4/3 E* sqrt(R) delta^1.5,
// t_c = 2 delta_max / v * int_0^1 (1 - x^2.5)^(-1/2) dx, the integral = 0.4 B(0.4, 0.5).
Hertz hertz(double m, double r, double e_star, double v) {
  const double overlap = std::pow(15.0 * m * v * v / (16.0 * e_star * std::sqrt(r)), 0.4);
  const double integral = 0.4 * std::tgamma(0.4) * std::sqrt(std::numbers::pi) / std::tgamma(0.9);
  return {overlap, 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(overlap, 1.5), 2.0 * overlap / v * integral};
}

double e_star(const Material& a, const Material& b) {
  return 1.0 / ((1 - a.poisson * a.poisson) / a.young + (1 - b.poisson * b.poisson) / b.young);
}

// A sphere flying at v onto the floor z = 0 (a wall 1000 times stiffer, as YADE's scripts do).
Impact wall_impact(const Material& ball, double radius, const Vec3& v, double steps_per_contact,
                   const nlohmann::json& law = nlohmann::json::object()) {
  Simulation sim("hertz_mindlin", law);
  const auto m = sim.add_material(ball);
  Material rigid = ball;
  rigid.name = "rigid";
  rigid.young *= 1000.0;
  const auto w = sim.add_material(rigid);
  const auto floor = sim.add_wall_group("floor");
  sim.add_wall(Wall{.material = w, .group = floor});
  const auto id = sim.add_sphere(Vec3(0, 0, radius + 1e-7), radius, m, {.velocity = v});
  const double mass = sim.clumps().mass[id];
  const Hertz h = hertz(mass, radius, e_star(ball, rigid), -v.z());
  sim.set_time_step(h.duration / steps_per_contact);
  Impact out;
  int touching = 0;
  bool started = false;
  for (int k = 0; k < 100 * steps_per_contact; ++k) {
    sim.step();
    const bool now = sim.wall_pairs().size() > 0 && in_contact(sim.wall_pairs().state[0]);
    if (now) {
      started = true;
      ++touching;
      out.max_overlap = std::max(out.max_overlap, radius - sim.spheres().position[0].z());
      out.max_force = std::max(out.max_force, sim.wall_pairs().normal_force[0]);
    } else if (started) {
      break;
    }
  }
  out.duration = touching * sim.time_step();
  out.velocity_after = sim.clumps().velocity[id];
  out.spin_after = sim.clumps().angular_velocity[id];
  return out;
}

TEST(SolverChungOoi, Test1TwoGlassSpheresCollideAsHertzSays) {
  // Glass, R = 10 mm, 10 m/s each (relative 20 m/s), no gravity, no damping. The note's Hertz
  // numbers: delta_max = 274.1 um, F_max = 10.70 kN, t_c = 40.3 us.
  const Material glass = make_material("glass", 48e9, 0.2, 2800, 0.35);
  Simulation sim("hertz_mindlin");
  const auto m = sim.add_material(glass);
  const double r = 0.01;
  sim.add_sphere(Vec3(-r - 1e-7, 0, 0), r, m, {.velocity = Vec3(10, 0, 0)});
  sim.add_sphere(Vec3(r + 1e-7, 0, 0), r, m, {.velocity = Vec3(-10, 0, 0)});
  const double mass = sim.clumps().mass[0];
  const Hertz h = hertz(0.5 * mass, 0.5 * r, e_star(glass, glass), 20.0);
  EXPECT_NEAR(h.overlap, 274.1e-6, 0.1e-6);
  EXPECT_NEAR(h.force, 10.70e3, 0.01e3);
  EXPECT_NEAR(h.duration, 40.3e-6, 0.1e-6);
  sim.set_time_step(h.duration / 1000);
  double max_overlap = 0, max_force = 0;
  int touching = 0;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    const PairList& pl = sim.sphere_pairs();
    if (pl.size() == 1 && in_contact(pl.state[0])) {
      ++touching;
      max_overlap = std::max(max_overlap, 2 * r - (sim.spheres().position[1] - sim.spheres().position[0]).norm());
      max_force = std::max(max_force, pl.normal_force[0]);
    }
  }
  EXPECT_NEAR(max_overlap, h.overlap, 1e-3 * h.overlap);
  EXPECT_NEAR(max_force, h.force, 1e-3 * h.force);
  EXPECT_NEAR(touching * sim.time_step(), h.duration, 3e-3 * h.duration);
  // Elastic: both rebound at 10 m/s, momentum stays zero.
  EXPECT_NEAR(sim.clumps().velocity[0].x(), -10.0, 1e-3);
  EXPECT_NEAR(sim.clumps().velocity[1].x(), 10.0, 1e-3);
  EXPECT_NEAR(sim.clumps().velocity[0].x() + sim.clumps().velocity[1].x(), 0.0, 1e-12);
}

TEST(SolverChungOoi, Test2SphereOnRigidPlaneAsHertzSays) {
  // Al alloy (nu = 0.33) and Mg alloy, R = 0.1 m, 0.2 m/s. The note's rigid-plane numbers:
  // Al 49.30 um, 11.47 kN, 725 us; Mg 52.12 um, 7.23 kN, 767 us. A 1000x stiffer plane is
  // 0.1 % softer in E*, i.e. 0.04 % more overlap: inside the 0.2 % allowed here.
  struct Case {
    Material m;
    double overlap, force, duration;
  } cases[] = {{make_material("al", 70e9, 0.33, 2699, 0.3), 49.30e-6, 11.47e3, 725e-6},
               {make_material("mg", 40e9, 0.35, 1800, 0.3), 52.12e-6, 7.23e3, 767e-6}};
  for (const Case& c : cases) {
    const Impact i = wall_impact(c.m, 0.1, Vec3(0, 0, -0.2), 1000);
    EXPECT_NEAR(i.max_overlap, c.overlap, 2e-3 * c.overlap) << c.m.name;
    EXPECT_NEAR(i.max_force, c.force, 2e-3 * c.force) << c.m.name;
    EXPECT_NEAR(i.duration, c.duration, 3e-3 * c.duration) << c.m.name;
    EXPECT_NEAR(i.velocity_after.z(), 0.2, 1e-4) << c.m.name;
  }
}

// Reference for test 3: the same Hertz spring with Tsuji's dashpot (cn = alpha sqrt(m) delta^1/4,
// no attraction) integrated by RK4 with 20000 steps per contact: independent of the engine.
double tsuji_restitution(double m, double kno, double alpha, double v0) {
  double x = 0, v = v0;  // x = overlap, v = d(overlap)/dt
  const auto acc = [&](double xx, double vv) {
    if (xx <= 0) return 0.0;
    const double f = kno * std::pow(xx, 1.5) + alpha * std::sqrt(m) * std::pow(xx, 0.25) * vv;
    return -std::max(f, 0.0) / m;
  };
  const double dt = hertz(m, 1, kno * 0.75, v0).duration / 20000;  // kno = 4/3 E* sqrt(1) here
  do {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = acc(x + dt * k3x, v + dt * k3v);
    x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  } while (x > 0);
  return -v / v0;
}

TEST(SolverChungOoi, Test3PrescribedRestitutionIsMet) {
  // Al oxide, R = 2.5 mm, 3.9 m/s onto a rigid plane. Chung & Ooi's criterion: |e_out - e_in| < 1 %.
  // YADE's Chung & Ooi script sets betan from Thornton et al. (2013)'s fit for a Hertz dashpot without
  // attraction; the note lists e = 0.2 -> 0.667, 0.4 -> 0.324, 0.6 -> 0.165, 0.8 -> 0.068,
  // 0.9 -> 0.031, 0.98 -> 0.008 (three digits, so e_out carries ~0.5 % from the rounding of betan).
  const Material alox = make_material("alox", 380e9, 0.23, 4000, 0.35);
  const struct {
    double e, betan;
  } table[] = {{0.2, 0.667}, {0.4, 0.324}, {0.6, 0.165}, {0.8, 0.068}, {0.9, 0.031}, {0.98, 0.008}};
  for (const auto& row : table) {
    const Impact i = wall_impact(alox, 2.5e-3, Vec3(0, 0, -3.9), 500, {{"betan", row.betan}, {"betas", 0.0}});
    EXPECT_NEAR(i.velocity_after.z() / 3.9, row.e, 0.01 * row.e) << "e " << row.e;
  }
  // The elastic peak of the note for Al oxide: 8.09 um, 615 N, 6.10 us.
  const Impact elastic = wall_impact(alox, 2.5e-3, Vec3(0, 0, -3.9), 1000);
  EXPECT_NEAR(elastic.max_overlap, 8.09e-6, 0.01e-6);
  EXPECT_NEAR(elastic.max_force, 615, 1);
  EXPECT_NEAR(elastic.duration, 6.10e-6, 0.02e-6);
}

TEST(SolverChungOoi, Test3TsujiRestitutionMatchesItsDashpotOde) {
  // YADE's en option maps en to a Tsuji dashpot; that map is approximate for Hertz contacts, so
  // the engine is checked against the dashpot it defines: an independent RK4 integration.
  const Material alox = make_material("alox", 380e9, 0.23, 4000, 0.35);
  Material rigid = alox;
  rigid.young *= 1000;
  const double r = 2.5e-3, m = 4000 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double es = e_star(alox, rigid), r_eq = r * 1e8 / (1e8 + 1);
  for (double en : {0.2, 0.5, 0.8, 0.98, 1.0}) {
    const Impact i = wall_impact(alox, r, Vec3(0, 0, -3.9), 500, {{"en", en}});
    const double le = std::log(en);
    const double alpha = -2 * std::sqrt(5.0 / 6.0) * le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi) *
                         std::sqrt(2 * es * std::sqrt(r_eq));
    const double expected = tsuji_restitution(m, 4.0 / 3.0 * es * std::sqrt(r_eq), alpha, 3.9);
    EXPECT_NEAR(i.velocity_after.z() / 3.9, expected, 2e-3) << "en " << en;
  }
}

TEST(SolverChungOoi, Test4ObliqueImpactReboundsAsRigidBodyTheorySays) {
  // Al oxide, R = 2.5 mm, |v| = 3.9 m/s at theta from the normal, mu = 0.092, en = 0.98. The contact
  // slides throughout when tan(theta) > 7/2 mu (1 + e_n), theta > 32.5 deg; then the tangential
  // velocity ratio is 1 - mu (1 + e_n)/tan(theta) and the spin 5 mu (1 + e_n) v cos(theta) / (2 R).
  // The note lists 40 deg: 0.783, 544 rad/s ... 80 deg: 0.968, 123 rad/s (e_n = 0.98).
  const Material alox = make_material("alox", 380e9, 0.23, 4000, 0.092);
  const double r = 2.5e-3, v = 3.9, mu = 0.092;
  struct Row {
    double deg, ratio, spin;
  } rows[] = {{40, 0.783, 544}, {50, 0.847, 457}, {60, 0.895, 355}, {70, 0.934, 243}, {80, 0.968, 123}};
  for (const Row& row : rows) {
    const double th = row.deg * std::numbers::pi / 180;
    const Vec3 v0(v * std::sin(th), 0, -v * std::cos(th));
    const Impact i = wall_impact(alox, r, v0, 500, {{"en", 0.98}});
    const double en = i.velocity_after.z() / (v * std::cos(th));  // the normal restitution it got
    const double ratio = i.velocity_after.x() / v0.x();
    EXPECT_NEAR(ratio, 1 - mu * (1 + en) / std::tan(th), 2e-3) << row.deg;
    // The spin is 0.2 % lower: the shear spring sticks for the first steps of the contact.
    EXPECT_NEAR(std::abs(i.spin_after.y()), 5 * mu * (1 + en) * v * std::cos(th) / (2 * r), 5e-3 * row.spin) << row.deg;
    EXPECT_NEAR(ratio, row.ratio, 5e-3) << row.deg;
    EXPECT_NEAR(std::abs(i.spin_after.y()), row.spin, 0.01 * row.spin) << row.deg;
    // The rebound angle from the normal: tan(theta') = v_t' / v_n'.
    const double rebound = std::atan2(i.velocity_after.x(), i.velocity_after.z());
    EXPECT_NEAR(std::tan(rebound), ratio * std::tan(th) / en, 1e-9) << row.deg;
  }
  // Sticking regime (theta < 32.5 deg): friction cannot pass more than mu times the normal impulse,
  // so the spin stays below the sliding formula and the tangential ratio below 1; with tangential
  // compliance the spin may exceed the rigid limit 5 v sin(theta) / (7 R) (Maw-Barber-Fawcett).
  for (double deg : {10.0, 20.0, 30.0}) {
    const double th = deg * std::numbers::pi / 180;
    const Vec3 v0(v * std::sin(th), 0, -v * std::cos(th));
    const Impact i = wall_impact(alox, r, v0, 500, {{"en", 0.98}});
    EXPECT_LT(std::abs(i.spin_after.y()), 5 * mu * (1 + 0.98) * v * std::cos(th) / (2 * r)) << deg;
    EXPECT_LT(i.velocity_after.x() / v0.x(), 1.0) << deg;
    EXPECT_GT(i.velocity_after.x() / v0.x(), -1.0) << deg;
  }
}

}  // namespace
}  // namespace ballast::dem
