// The whole engine (Simulation with "hertz_mindlin": neighbour lists, contact pass, walls, leap-frog
// motion) against YADE 2023.02a's single-contact Hertz-Mindlin histories (tests/solver/laws/data, made
// by scripts/oracles/yade/single_contact.py): normal loading and unloading, separation and a fresh
// contact; loading, then tangential sliding with spins, reversal and unloading; against a sphere and
// against a Hertzian wall. Both bodies move as YADE moved them (prescribed velocities, set between
// the force pass and the motion as YADE's script does). Tolerance: oracle_compare.h, 1e-6 relative.
// The damped case is left to tests/solver/laws (force_loop_oracle_test): YADE damps two prescribed
// bodies with their masses, while the engine gives a body that does not follow forces no mass.
#include <gtest/gtest.h>

#include "ballast/dem/simulation.h"
#include "oracle_compare.h"

namespace ballast::dem::oracle {
namespace {

class HmEngineYadeOracle : public ::testing::TestWithParam<const char*> {};

TEST_P(HmEngineYadeOracle, EngineEqualsYade) {
  const Case& c = data_suite().get(GetParam());
  ASSERT_TRUE(c.prescribed);
  ASSERT_EQ(c.betan, 0.0);
  Simulation sim("hertz_mindlin");
  const auto m1 = sim.add_material(data_suite().materials.at(c.bodies[0].material));
  const auto m2 = c.bodies[1].material == c.bodies[0].material
                      ? m1
                      : sim.add_material(data_suite().materials.at(c.bodies[1].material));
  const bool wall = !c.bodies[0].sphere;
  std::vector<std::uint32_t> ids;  // engine clump of YADE body 0 (spheres only) and 1
  if (wall) {
    const auto g = sim.add_wall_group("wall");
    Vec3 n = Vec3::Zero();
    n[c.bodies[0].axis] = c.bodies[1].pos0[c.bodies[0].axis] > c.bodies[0].pos0[c.bodies[0].axis] ? 1.0 : -1.0;
    const Vec3 u = n.unitOrthogonal();
    sim.add_wall(Wall{.centre = c.bodies[0].pos0, .normal = n, .u = u, .v = n.cross(u), .material = m1, .group = g});
  } else {
    ids.push_back(sim.add_sphere(c.bodies[0].pos0, c.bodies[0].radius, m1, {.dynamic = false}));
  }
  ids.push_back(sim.add_sphere(c.bodies[1].pos0, c.bodies[1].radius, m2, {.dynamic = false}));
  const auto prescribe = [&](std::size_t row) {
    for (std::size_t b = 0; b < ids.size(); ++b) {
      const int yade_body = wall ? 1 : static_cast<int>(b);
      sim.set_velocity(ids[b], c.rows[row].v[yade_body]);
      sim.set_angular_velocity(ids[b], c.rows[row].w[yade_body]);
    }
  };
  prescribe(0);
  std::size_t next = 1;
  sim.set_after_forces([&](Simulation&) {
    if (next < c.rows.size()) prescribe(next++);
  });
  sim.set_time_step(c.dt);
  const Peaks p = peaks(c);
  std::size_t touching = 0;
  for (const Row& y : c.rows) {
    SCOPED_TRACE(c.name + " step " + std::to_string(y.step));
    sim.step();
    const PairList& pl = wall ? sim.wall_pairs() : sim.sphere_pairs();
    ASSERT_EQ(pl.size(), 1u);
    ASSERT_EQ(in_contact(pl.state[0]), y.real);
    if (!y.real) continue;
    ++touching;
    ASSERT_TRUE(close(pl.normal_force[0], y.normal_force.norm(), p.force));
    for (int a = 0; a < 3; ++a) {  // the engine stores YADE's f, the force on body 1: -(Fn n + Fs)
      ASSERT_TRUE(close(pl.force_at(0)[a], -(y.normal_force + y.shear_force)[a], p.force)) << a;
      ASSERT_TRUE(close(pl.state[0].shear_force[a], y.shear_elastic[a], p.force)) << a;
      ASSERT_TRUE(close(pl.state[0].normal[a], y.normal[a], 1.0)) << a;
    }
    ASSERT_TRUE(close(pl.normal_stiffness[0], y.kn, p.stiffness));
    ASSERT_EQ(pl.state[0].sliding, y.sliding);
  }
  EXPECT_GT(touching, 100u);
}

INSTANTIATE_TEST_SUITE_P(Cases, HmEngineYadeOracle,
                         ::testing::Values("hm_sphere_normal", "hm_sphere_slide", "hm_wall_normal", "hm_wall_slide"));

}  // namespace
}  // namespace ballast::dem::oracle
