#include "ballast/dem/geometry/specimen_cloud.h"

#include "ballast/dem/geometry/clump_count.h"

namespace ballast::dem {

SpecimenCloud specimen_cloud(const std::vector<Sphere>& clump, const SpecimenRecipe& recipe, double density,
                             std::uint64_t seed, double clearance) {
  SpecimenCloud cloud;
  cloud.clump = build_clump_template(clump);
  cloud.count = clump_count(recipe.mass, density, cloud.clump.volume);
  // The cloud stands on the floor: falling from higher up would only cost time.
  CloudRegion region;
  region.x_max = recipe.box.length;
  region.y_max = recipe.box.width;
  region.clearance = clearance;
  cloud.poses = loose_cloud(cloud.clump, cloud.count, region, seed);
  return cloud;
}

}  // namespace ballast::dem
