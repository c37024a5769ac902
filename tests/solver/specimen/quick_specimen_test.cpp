#include <gtest/gtest.h>

#include "ballast/config.h"
#include "ballast/dem/geometry/specimen_cloud.h"
#include "ballast/dem/specimen/make_specimen.h"

namespace ballast::dem {
namespace {

// The quick profile's specimens, as the workflow makes them (pipeline/paper.flow: repeats 1 and 2,
// seeds 2 and 3 by make-specimen's rule seed = repeat + 1). The profile documents its own target
// porosity: a box under five clump lengths wide cannot reach the paper's 0.446
// (shared/research/half-scale-trial.md).
class SpecimenQuick : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(SpecimenQuick, ReachesItsTargetPorosity) {
  const Study study = load_study(BALLAST_SOURCE_DIR "/config/paper.json", "quick");
  const SpecimenSettings s = specimen_settings(study, "calcite_cdm", GetParam());
  const Specimen sp = make_specimen(s, specimen_cloud(s.clump, s.recipe, s.ballast.density, s.seed));
  EXPECT_EQ(sp.info.clumps, 265);  // 2.08 kg / (2822.2 kg/m3 x 2.77764e-6 m3) = 265.3
  EXPECT_TRUE(sp.info.settled);
  EXPECT_TRUE(sp.info.reached_target) << "porosity after " << sp.info.cycle_porosity.size()
                                      << " cycles: " << sp.info.porosity;
  EXPECT_LE(sp.info.porosity, study.specimen.target_porosity);
}

INSTANTIATE_TEST_SUITE_P(WorkflowSeeds, SpecimenQuick, ::testing::Values(2u, 3u));

}  // namespace
}  // namespace ballast::dem
