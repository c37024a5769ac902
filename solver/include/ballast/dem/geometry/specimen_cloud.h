#pragma once
// The geometric start of a specimen: the checked template, the clump count from the specimen's mass
// and the loose cloud over the box floor. Kept in the geometry library so that the engine's library,
// which settles and compacts the cloud, needs no CGAL.
#include <cstdint>
#include <vector>

#include "ballast/config.h"
#include "ballast/dem/geometry/clump_template.h"
#include "ballast/dem/geometry/loose_cloud.h"

namespace ballast::dem {

struct SpecimenCloud {
  ClumpTemplate clump;
  int count = 0;
  std::vector<ClumpPose> poses;  // standing on the floor z = 0, inside [0, length] x [0, width]
};

// density: the ballast's true density (the count follows the weighed mass). Throws TemplateError or
// std::invalid_argument.
SpecimenCloud specimen_cloud(const std::vector<Sphere>& clump, const SpecimenRecipe& recipe, double density,
                             std::uint64_t seed, double clearance = 0.05);

}  // namespace ballast::dem
