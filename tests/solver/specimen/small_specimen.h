#pragma once
// A specimen small enough for the default suite: the paper's clump and Calcite (config/paper.json),
// 24 clumps in a 60 x 60 mm box, the plate cycling to 300 N. Its numbers test the machinery, not
// the paper.
#include "ballast/config.h"
#include "ballast/dem/geometry/specimen_cloud.h"
#include "ballast/dem/specimen/make_specimen.h"

namespace ballast::dem::testing {

inline SpecimenSettings small_specimen_settings(std::uint64_t seed) {
  const Study study = load_study(BALLAST_SOURCE_DIR "/config/paper.json");
  SpecimenSettings s = specimen_settings(study, "calcite_cdm", seed);
  s.recipe.box.length = s.recipe.box.width = 0.06;
  s.recipe.mass = 24 * 2822.2 * 2.777637e-6;  // 24 clumps
  s.recipe.precompaction_force = 300;
  s.recipe.precompaction_max_cycles = 2;
  return s;
}

inline Specimen small_specimen(std::uint64_t seed) {
  const SpecimenSettings s = small_specimen_settings(seed);
  return make_specimen(s, specimen_cloud(s.clump, s.recipe, s.ballast.density, seed));
}

}  // namespace ballast::dem::testing
