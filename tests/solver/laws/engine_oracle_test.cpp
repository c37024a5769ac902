// The whole engine (Simulation with the "cdm" law: neighbour lists, contact pass, leap-frog) on
// YADE's CDM regression set-up (checkHertzExtended.py, shared/research/contact-laws.md §2.7 a):
// a free sphere starts touching a fixed sphere or a wall and moves onto it at 0.05 m/s, no
// gravity, no damping. Every step is compared with YADE 2023.02a's recording of the same run
// (data/cdm_check_*.csv), and the per-step contact statistics with YADE's flags (§2.6).
#include <gtest/gtest.h>

#include "ballast/dem/simulation.h"
#include "oracle_compare.h"

namespace ballast::dem::oracle {
namespace {

struct EngineRun {
  Simulation sim{"cdm"};
  std::uint32_t moving = 0;
};

void set_up(EngineRun& run, const Case& c) {
  Simulation& sim = run.sim;
  const auto mat = sim.add_material(data_suite().materials.at("check"));
  const int m = c.bodies[0].dynamic ? 0 : 1;  // the free sphere
  const Body& free_body = c.bodies[m];
  const Body& other = c.bodies[1 - m];
  run.moving = sim.add_sphere(free_body.pos0, free_body.radius, mat, BodyMotion{.velocity = c.rows[0].v[m]});
  if (other.sphere) {
    sim.add_sphere(other.pos0, other.radius, mat, BodyMotion{.dynamic = false});
  } else {
    const auto group = sim.add_wall_group("wall");
    Vec3 n = Vec3::Zero();
    n[other.axis] = free_body.pos0[other.axis] > other.pos0[other.axis] ? 1.0 : -1.0;
    sim.add_wall(Wall{.centre = other.pos0, .normal = n, .material = mat, .group = group});
  }
  sim.set_gravity(Vec3::Zero());
  sim.set_numerical_damping(0.0);
  sim.set_time_step(c.dt);
}

void expect_engine_equals_yade(const std::string& name) {
  const Case& c = data_suite().get(name);
  EngineRun run;
  set_up(run, c);
  const int m = c.bodies[0].dynamic ? 0 : 1;
  const Vec3 start = c.bodies[m].pos0;
  const Peaks p = peaks(c);
  double travel = 0;
  for (const Row& y : c.rows) travel = std::max(travel, (y.x[m] - start).norm());
  for (const Row& y : c.rows) {
    SCOPED_TRACE(name + " step " + std::to_string(y.step));
    // where the engine's forces of this step are computed, as a displacement from the start
    const Vec3 x = run.sim.clumps().position[run.moving];
    ASSERT_TRUE(close(x - start, y.x[m] - start, travel));
    run.sim.step();
    const PairList& pl = c.bodies[0].sphere && c.bodies[1].sphere ? run.sim.sphere_pairs() : run.sim.wall_pairs();
    const ContactStatistics stats = run.sim.contact_statistics();
    EXPECT_EQ(stats.contacts, y.real ? 1u : 0u);  // non-fatal: YADE counts a touching pair too
    if (!y.real || stats.contacts == 0) continue;
    ASSERT_EQ(pl.size(), 1u);
    ASSERT_TRUE(close(pl.normal_force[0], y.normal_force.norm(), p.force));
    ASSERT_TRUE(close(pl.state[0].radius, y.radius, p.radius));
    ASSERT_EQ(pl.state[0].yielding, y.yielding);
    ASSERT_EQ(stats.yielding_ratio, y.yielding ? 1.0 : 0.0);
    ASSERT_EQ(stats.sliding_ratio, y.sliding ? 1.0 : 0.0);
    ASSERT_TRUE(close(stats.mean_normal_force, y.normal_force.norm(), p.force));
  }
}

TEST(CdmEngineYadeOracle, SphereSphereCollision) { expect_engine_equals_yade("cdm_check_sphere"); }
TEST(CdmEngineYadeOracle, SphereWallCollision) { expect_engine_equals_yade("cdm_check_wall"); }

// checkHertzExtended.py's own numbers after 40 steps, to its 1e-5.
TEST(CdmEngineYadeOracle, RegressionCheckValues) {
  struct Expected {
    const char* name;
    double overlap, force, radius;
  };
  for (const Expected& e : {Expected{"cdm_check_sphere", 7.43693e-05, 168.4617, 0.0639842},
                            Expected{"cdm_check_wall", 5.61227e-05, 459.1828, 0.1056368}}) {
    SCOPED_TRACE(e.name);
    const Case& c = data_suite().get(e.name);
    EngineRun run;
    set_up(run, c);
    Vec3 x;
    for (int k = 0; k < 40; ++k) {
      x = run.sim.clumps().position[run.moving];  // the place of the last force evaluation
      run.sim.step();
    }
    const double overlap = c.bodies[0].sphere && c.bodies[1].sphere
                               ? 0.2 - (x - c.bodies[c.bodies[0].dynamic ? 1 : 0].pos0).norm()
                               : 0.1 - std::abs(x.z());
    const PairList& pl = c.bodies[0].sphere && c.bodies[1].sphere ? run.sim.sphere_pairs() : run.sim.wall_pairs();
    EXPECT_NEAR(overlap, e.overlap, 1e-5 * e.overlap);
    EXPECT_NEAR(pl.normal_force[0], e.force, 1e-5 * e.force);
    EXPECT_NEAR(pl.state[0].radius, e.radius, 1e-5 * e.radius);
  }
}

}  // namespace
}  // namespace ballast::dem::oracle
