#include "ballast/dem/specimen/make_specimen.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "ballast/dem/specimen/porosity.h"
#include "small_specimen.h"

namespace ballast::dem {
namespace {

TEST(SpecimenMake, SmallSpecimenSettlesCompactsAndStaysInItsBox) {
  const Specimen sp = testing::small_specimen(1);
  const SpecimenInfo& info = sp.info;
  EXPECT_EQ(info.clumps, 24);
  EXPECT_EQ(sp.sim.clumps().size(), 24u);
  EXPECT_TRUE(info.settled);
  EXPECT_GE(info.cycle_porosity.size(), 1u);
  EXPECT_LE(info.cycle_porosity.size(), 2u);
  // Porosity from the definition (Sect. 3.3), with the solid volume 24 x 2.77764e-6 m3.
  EXPECT_NEAR(info.solid_volume, 24 * 2.777637e-6, 1e-11);
  EXPECT_NEAR(info.porosity, porosity(info.solid_volume, 0.06, 0.06, info.height), 1e-12);
  // A 60 mm box is little more than two clumps wide: loose, but a packing, not a cloud.
  EXPECT_GT(info.porosity, 0.35);
  EXPECT_LT(info.porosity, 0.75);
  const Spheres& s = sp.sim.spheres();
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec3& x = s.position[k];
    ASSERT_GT(x.x(), 0);
    ASSERT_LT(x.x(), 0.06);
    ASSERT_GT(x.y(), 0);
    ASSERT_LT(x.y(), 0.06);
    ASSERT_GT(x.z(), 0);
    ASSERT_LT(x.z(), info.height);
  }
}

TEST(SpecimenMake, SameSeedSameSpecimenOtherSeedOther) {
  const Specimen a = testing::small_specimen(3), b = testing::small_specimen(3), c = testing::small_specimen(4);
  ASSERT_EQ(a.sim.spheres().size(), b.sim.spheres().size());
  double same = 0, other = 0;
  for (std::size_t k = 0; k < a.sim.spheres().size(); ++k) {
    same = std::max(same, (a.sim.spheres().position[k] - b.sim.spheres().position[k]).norm());
    other = std::max(other, (a.sim.spheres().position[k] - c.sim.spheres().position[k]).norm());
  }
  EXPECT_EQ(same, 0.0);
  EXPECT_EQ(a.info.porosity, b.info.porosity);
  EXPECT_EQ(a.info.steps, b.info.steps);
  EXPECT_GT(other, 1e-3);
}

TEST(SpecimenMake, SnapshotKeepsTheSpecimenAndItsRecord) {
  const Specimen sp = testing::small_specimen(2);
  const auto path = std::filesystem::temp_directory_path() / "ballast_specimen_snapshot_test.h5";
  save_specimen(sp, path);
  Simulation loaded("cdm");
  const SpecimenInfo info = read_specimen_info(path, &loaded);
  std::filesystem::remove(path);
  EXPECT_EQ(info.seed, 2u);
  EXPECT_EQ(info.clumps, sp.info.clumps);
  EXPECT_EQ(info.porosity, sp.info.porosity);
  EXPECT_EQ(info.cycle_porosity, sp.info.cycle_porosity);
  EXPECT_EQ(info.model, "calcite_cdm");
  ASSERT_EQ(loaded.spheres().size(), sp.sim.spheres().size());
  for (std::size_t k = 0; k < loaded.spheres().size(); ++k)
    ASSERT_EQ(loaded.spheres().position[k], sp.sim.spheres().position[k]);
}

// Sect. 3.3 lowers the friction for settling only; a configured pre-compaction friction acts while
// the plate cycles and the specimen leaves with the ballast's own friction either way.
TEST(SpecimenMake, PrecompactionFrictionActsOnlyWhileThePlateCycles) {
  SpecimenSettings s = testing::small_specimen_settings(1);
  const Specimen own = make_specimen(s, specimen_cloud(s.clump, s.recipe, s.ballast.density, 1));
  s.recipe.precompaction_friction = 0.05;  // the laws refuse mu = 0
  const Specimen slippery = make_specimen(s, specimen_cloud(s.clump, s.recipe, s.ballast.density, 1));
  EXPECT_EQ(own.sim.materials()[0].friction, s.ballast.friction);
  EXPECT_EQ(slippery.sim.materials()[0].friction, s.ballast.friction);
  // Same cloud and settling, so the first cycle is where the two part: slippery clumps pack closer.
  ASSERT_FALSE(own.info.cycle_porosity.empty());
  ASSERT_FALSE(slippery.info.cycle_porosity.empty());
  EXPECT_LT(slippery.info.cycle_porosity.front(), own.info.cycle_porosity.front());
}

TEST(SpecimenMake, UnknownModelIsAConfigError) {
  const Study study = load_study(BALLAST_SOURCE_DIR "/config/paper.json");
  EXPECT_THROW(specimen_settings(study, "granite", 1), ConfigError);
}

}  // namespace
}  // namespace ballast::dem
