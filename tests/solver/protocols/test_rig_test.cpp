// The shear box around a specimen (protocols/test_rig.h). Expected numbers: the tiny profile's box
// (tiny_rig.h) and the paper's clump (Sect. 3.1: radii 7, 5.8, 5 mm touching pairwise, longest axis
// 25.6 mm, volume 4/3 pi (7^3 + 5.8^3 + 5^3) mm3 = 2.7777e-6 m3).
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <string>

#include "ballast/dem/protocols/test_run.h"
#include "scenes.h"

namespace ballast::dem {
namespace {

std::size_t walls_in(const Simulation& sim, std::uint32_t group) {
  return static_cast<std::size_t>(
      std::count_if(sim.walls().begin(), sim.walls().end(), [group](const Wall& w) { return w.group == group; }));
}

TEST(TestRig, BuildsTheSplitBoxAroundTheSpecimen) {
  const Study study = scenes::study(scenes::Scale::tiny);
  const Simulation& specimen = scenes::specimen(scenes::Scale::tiny);
  const RiggedTest t = scenes::rig(study, scenes::Scale::tiny, study.material("kieselkalk"), "cdm");
  const Rig& rig = t.rig;
  EXPECT_EQ(t.sim.wall_group(rig.lower).name, "lower_frame");
  EXPECT_EQ(t.sim.wall_group(rig.upper).name, "upper_frame");
  EXPECT_EQ(t.sim.wall_group(rig.plate).name, "plate");
  EXPECT_EQ(walls_in(t.sim, rig.lower), 6u);  // floor, four sides, lip
  EXPECT_EQ(walls_in(t.sim, rig.upper), 5u);  // four sides, lip
  EXPECT_EQ(walls_in(t.sim, rig.plate), 1u);
  EXPECT_NEAR(rig.origin.norm(), 0.0, 1e-12);  // the specimen module's box stands at the origin
  EXPECT_NEAR(rig.length, 60e-3, 1e-12);
  EXPECT_NEAR(rig.width, 60e-3, 1e-12);
  EXPECT_NEAR(rig.split_height, 30e-3, 1e-12);

  double top = 0;
  for (std::size_t k = 0; k < specimen.spheres().size(); ++k)
    top = std::max(top, specimen.spheres().position[k].z() + specimen.spheres().radius[k]);
  EXPECT_DOUBLE_EQ(rig.plate_start, top);
  EXPECT_NEAR(rig.solid_volume, specimen.clumps().size() * 2.7777e-6, specimen.clumps().size() * 1e-10);
  EXPECT_NEAR(rig.particle_size, 25.6e-3, 1e-9);
  EXPECT_DOUBLE_EQ(rig.particle_density, 2660.0);  // Kieselkalk, Table 1, no density scaling

  ASSERT_EQ(t.sim.clumps().size(), specimen.clumps().size());
  for (std::size_t k = 0; k < specimen.spheres().size(); ++k) {
    ASSERT_LT((t.sim.spheres().position[k] - specimen.spheres().position[k]).norm(), 1e-12);
    ASSERT_EQ(t.sim.materials()[t.sim.spheres().material[k]].name, "kieselkalk");
  }
  EXPECT_DOUBLE_EQ(t.sim.time_step(), 0.5 * t.sim.stable_time_step().limit);  // time_step_safety
  EXPECT_EQ(worst_escape(t.sim, rig).distance, 0.0);
}

TEST(TestRig, RefusesASpecimenOfAnotherBoxOrWithoutOne) {
  const Study quick = scenes::study(scenes::Scale::tiny, {{"specimen", {{"box", {{"length", "120 mm"}, {"width", "120 mm"}}}}}});
  try {
    scenes::rig(quick, scenes::Scale::tiny, quick.material("calcite"), "cdm");
    ADD_FAILURE() << "a 60 mm specimen was rigged in a 120 mm box";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("its box is 60 mm x 60 mm but the configuration's is 120 mm x 120 mm"),
              std::string::npos)
        << e.what();
  }
  Simulation bare("cdm");
  bare.add_material(quick.material("calcite"));
  bare.add_sphere(Vec3(0.01, 0.01, 0.01), 0.005, 0);
  EXPECT_THROW(rig_test(bare, rig_setup(quick, quick.material("calcite"), "cdm")), std::invalid_argument);
}

TEST(TestRig, ASphereThatLeavesTheBoxStopsTheRun) {
  const Study study = scenes::study(scenes::Scale::tiny);
  RiggedTest t = scenes::rig(study, scenes::Scale::tiny, study.material("calcite"), "cdm");
  t.sim.set_velocity(0, Vec3(0, 0, 1e4));  // 29 mm per step: straight through the plate
  try {
    run_test(std::move(t), compression_plan(study), {});
    ADD_FAILURE() << "the run went on without the sphere";
  } catch (const TestStopped& e) {
    EXPECT_NE(std::string(e.what()).find("left the box"), std::string::npos) << e.what();
  }
}

// A shear test records only once it shears, but its consolidation is watched as well: before, a
// sphere that left during consolidation went unnoticed while the servo waited for its load.
TEST(TestRig, ASphereThatLeavesDuringConsolidationStopsTheShearTestAtOnce) {
  const Study study = scenes::study(scenes::Scale::tiny);
  RiggedTest t = scenes::rig(study, scenes::Scale::tiny, study.material("calcite"), "cdm");
  t.sim.set_velocity(0, Vec3(0, 0, 1e4));
  const TestPlan plan = shear_plan(study, 200.0);
  const double start = t.sim.time(), dt = t.sim.time_step();
  try {
    run_test(std::move(t), plan, {});
    ADD_FAILURE() << "the run went on without the sphere";
  } catch (const TestStopped& e) {
    const std::string what = e.what();
    ASSERT_NE(what.find("left the box"), std::string::npos) << what;
    // Found at the first sample interval, long before the consolidation's hold ends.
    const double at = std::stod(what.substr(what.rfind("t = ") + 4));
    EXPECT_LE(at - start, plan.sample_interval + 2 * dt) << what;
  }
}

}  // namespace
}  // namespace ballast::dem
