// The engine's own contact pass (LawForceLoop: geometry, contact creation and erasure, the law, the
// force and torque it hands on) against YADE 2023.02a on the single-contact histories of data/.
// The bodies are put where YADE had them each step; the pass must produce what YADE's
// InteractionLoop produced.
#include <gtest/gtest.h>

#include "ballast/dem/law_registry.h"
#include "ballast/dem/laws/cdm.h"
#include "ballast/dem/laws/hertz_mindlin.h"
#include "ballast/dem/model/walls.h"
#include "oracle_compare.h"

namespace ballast::dem::oracle {
namespace {

struct Scene {
  Spheres spheres;
  std::vector<PlacedWall> walls;
  PairList pairs;
  std::vector<PairConstants> constants;
};

Scene scene_of(const Case& c, const ForceLoop& loop) {
  Scene s;
  const auto& m = data_suite().materials;
  const Material& m1 = m.at(c.bodies[0].material);
  const Material& m2 = m.at(c.bodies[1].material);
  for (const Body& b : c.bodies) {
    if (!b.sphere) continue;
    s.spheres.position.push_back(b.pos0);
    s.spheres.velocity.push_back(Vec3::Zero());
    s.spheres.angular_velocity.push_back(Vec3::Zero());
    s.spheres.radius.push_back(b.radius);
    // YADE damps a pair of two kinematic bodies with m1 m2/(m1 + m2); give the pass the same.
    s.spheres.inverse_mass.push_back(b.mass > 0 ? 1.0 / b.mass : 0.0);
    s.spheres.clump.push_back(static_cast<std::uint32_t>(s.spheres.clump.size()));
    s.spheres.material.push_back(0);
    s.spheres.species.push_back(0);
    s.spheres.body_offset.push_back(Vec3::Zero());
  }
  s.pairs.resize(1);
  s.pairs.first[0] = 0;
  s.pairs.second[0] = c.bodies[0].sphere ? 1 : 0;
  s.pairs.type[0] = 0;
  double r0;
  if (c.bodies[0].sphere) {
    r0 = sphere_pair_radius(c.bodies[0].radius, c.bodies[1].radius);
  } else {
    // Where the sphere starts decides the side of a two-sided YADE wall (sense 0).
    const int ax = c.bodies[0].axis;
    Vec3 n = Vec3::Zero();
    n[ax] = c.bodies[1].pos0[ax] > c.bodies[0].pos0[ax] ? 1.0 : -1.0;
    const Vec3 u = n.unitOrthogonal();
    s.walls.push_back(PlacedWall{c.bodies[0].pos0, n, u, n.cross(u), unbounded, unbounded, Vec3::Zero(), 0});
    r0 = wall_pair_radius(c.bodies[1].radius);
  }
  s.constants.push_back(loop.combine(m1, m2, r0));
  return s;
}

void expect_pass_equals_yade(const std::string& name, const nlohmann::json& options) {
  const Case& c = data_suite().get(name);
  ASSERT_TRUE(c.hertzian) << "the engine's walls are Hertzian";
  const auto loop = make_force_loop(c.law == "cdm" ? "cdm" : "hertz_mindlin", options, name);
  Scene s = scene_of(c, *loop);
  const Peaks p = peaks(c);
  for (const Row& y : c.rows) {
    SCOPED_TRACE(name + " step " + std::to_string(y.step));
    std::size_t k = 0;
    for (int b = 0; b < 2; ++b) {
      if (!c.bodies[b].sphere) continue;
      s.spheres.position[k] = y.x[b];
      s.spheres.velocity[k] = y.v[b];
      s.spheres.angular_velocity[k] = y.w[b];
      ++k;
    }
    const ForceContext ctx{s.spheres, s.walls, s.constants, c.dt};
    if (c.bodies[0].sphere)
      loop->sphere_pairs(ctx, s.pairs);
    else
      loop->wall_pairs(ctx, s.pairs);
    const ContactState& st = s.pairs.state[0];
    // Non-fatal, so that one step of disagreement on whether the pair touches does not hide
    // how the rest of the history compares.
    EXPECT_EQ(in_contact(st), y.real);
    if (!y.real || !in_contact(st)) continue;
    ASSERT_TRUE(close(s.pairs.normal_force[0], y.normal_force.norm(), p.force));
    // the pass stores YADE's f, the force on body 1: -(Fn n + Fs)
    ASSERT_TRUE(close(s.pairs.force[0], -(y.normal_force + y.shear_force), p.force));
    ASSERT_TRUE(close(st.shear_force, y.shear_elastic, p.force));
    ASSERT_TRUE(close(s.pairs.normal_stiffness[0], y.kn, p.stiffness));
    ASSERT_EQ(st.sliding, y.sliding);
    if (c.law == "cdm") {
      ASSERT_TRUE(close(st.radius, y.radius, p.radius));
      ASSERT_EQ(st.yielding, y.yielding);
      ASSERT_TRUE(close(st.mu, y.mu, 1.0));
    }
  }
}

class ForceLoopYadeOracle : public ::testing::TestWithParam<const char*> {};

TEST_P(ForceLoopYadeOracle, PassEqualsYade) {
  const Case& c = data_suite().get(GetParam());
  expect_pass_equals_yade(c.name, c.betan > 0 ? nlohmann::json{{"betan", c.betan}} : nlohmann::json::object());
}

constexpr const char* kCases[] = {
    "hm_sphere_normal", "hm_sphere_slide",    "hm_sphere_slide_damped", "hm_wall_normal",
    "hm_wall_slide",    "cdm_sphere_normal",  "cdm_sphere_slide",       "cdm_sphere_slide_sdf",
    "cdm_sphere_mixed_sdf", "cdm_wall_normal", "cdm_wall_slide",        "cdm_wall_slide_sdf",
    "cdm_check_sphere", "cdm_check_wall",
};

INSTANTIATE_TEST_SUITE_P(Cases, ForceLoopYadeOracle, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace ballast::dem::oracle
