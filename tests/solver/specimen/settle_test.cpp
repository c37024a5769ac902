#include "ballast/dem/specimen/settle.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "ballast/dem/specimen/specimen_box.h"

namespace ballast::dem {
namespace {

Material material(const char* name, double young, double density, double friction) {
  Material m;
  m.name.assign(name);
  m.young = young;
  m.poisson = 0.2;
  m.density = density;
  m.friction = friction;
  return m;
}

// Four spheres of 5 mm dropped from up to 60 mm onto the floor of a 40 x 40 mm box; Calcite's
// elastic constants (Table 1) under Hertz-Mindlin.
struct Drop {
  Simulation sim{"hertz_mindlin"};
  std::uint32_t ballast = 0;
  SettleSettings settings;

  Drop() {
    ballast = sim.add_material(material("calcite", 60e9, 2822.2, 0.45));
    const std::uint32_t steel = sim.add_material(material("steel", 200e9, 7833.34, 0.2));
    for (int k = 0; k < 4; ++k)
      sim.add_sphere(Vec3(0.01 + 0.02 * (k % 2), 0.01 + 0.02 * (k / 2), 0.02 + 0.012 * k), 0.005, ballast);
    add_specimen_box(sim, 0.04, 0.04, 0.1, steel);
    sim.set_gravity(Vec3(0, 0, -9.81));
    sim.set_time_step(0.5 * sim.stable_time_step().limit);
    settings.ballast = ballast;
    settings.clump_size = 0.01;
    settings.min_time = 0.1;  // free fall from 60 mm takes 0.11 s
    settings.max_time = 2.0;
  }
};

TEST(SpecimenSettle, DroppedSpheresComeToRestBelowTheThreshold) {
  Drop d;
  const SettleResult r = settle(d.sim, d.settings);
  EXPECT_TRUE(r.settled);
  // Threshold: 1e-4 x M g d with M = 4 x 2822.2 x 4/3 pi (5 mm)^3 = 5.911e-3 kg, d = 10 mm.
  EXPECT_NEAR(r.threshold, 1e-4 * 5.9108e-3 * 9.81 * 0.01, 1e-11);
  EXPECT_LE(r.kinetic_energy, r.threshold);
  EXPECT_GE(r.time, d.settings.min_time);
  for (std::size_t k = 0; k < d.sim.spheres().size(); ++k)
    EXPECT_NEAR(d.sim.spheres().position[k].z(), 0.005, 1e-5);  // resting on the floor
}

TEST(SpecimenSettle, FrictionAndDampingHoldOnlyDuringSettling) {
  Drop d;
  double friction_seen = -1, damping_seen = -1;
  settle(d.sim, d.settings, [&](const PhaseProgress&) {
    friction_seen = d.sim.materials()[d.ballast].friction;
    damping_seen = d.sim.numerical_damping();
  });
  EXPECT_DOUBLE_EQ(friction_seen, 0.2);  // the paper's settling friction
  EXPECT_DOUBLE_EQ(damping_seen, 0.3);
  EXPECT_DOUBLE_EQ(d.sim.materials()[d.ballast].friction, 0.45);
  EXPECT_DOUBLE_EQ(d.sim.numerical_damping(), 0.0);
}

TEST(SpecimenSettle, GivesUpAtTheTimeLimit) {
  Drop d;
  d.settings.min_time = 0.005;
  d.settings.max_time = 0.03;  // still falling: the lowest sphere lands after 0.066 s
  const SettleResult r = settle(d.sim, d.settings);
  EXPECT_FALSE(r.settled);
  EXPECT_GT(r.kinetic_energy, r.threshold);
}

TEST(SpecimenSettle, RejectsBadSettings) {
  Drop d;
  d.settings.damping = 1.0;
  EXPECT_THROW(settle(d.sim, d.settings), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::dem
