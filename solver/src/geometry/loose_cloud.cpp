#include "ballast/dem/geometry/loose_cloud.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "ballast/dem/geometry/seeded_random.h"
#include "ballast/dem/parallel_sizes.h"

namespace ballast::dem {

std::vector<ClumpPose> loose_cloud(const ClumpTemplate& clump, int count, const CloudRegion& region,
                                   std::uint64_t seed) {
  const double r = clump.enclosing_radius;
  const double pitch = 2.0 * r * (1.0 + region.clearance);
  const double length = region.x_max - region.x_min, width = region.y_max - region.y_min;
  const int nx = static_cast<int>(std::floor(length / pitch));
  const int ny = static_cast<int>(std::floor(width / pitch));
  if (count < 0 || !(region.clearance >= 0) || nx < 1 || ny < 1)
    throw std::invalid_argument("loose cloud: " + std::to_string(count) + " clumps of enclosing radius " +
                                std::to_string(r) + " m with clearance " +
                                std::to_string(region.clearance) + " do not fit a footprint of " +
                                std::to_string(length) + " x " + std::to_string(width) + " m");
  // Sites fill the footprint evenly; the slack each site leaves is spent on random jitter, which
  // breaks the lattice without letting two enclosing spheres or a sphere and the footprint meet.
  const double wx = length / nx, wy = width / ny;
  const double jitter_x = 0.5 * (wx - 2.0 * r), jitter_y = 0.5 * (wy - 2.0 * r);
  const double jitter_z = 0.5 * (pitch - 2.0 * r);
  const int per_layer = nx * ny;

  SeededRandom random(seed);
  std::vector<int> sites(static_cast<std::size_t>(per_layer));
  std::vector<ClumpPose> cloud;
  cloud.reserve(static_cast<std::size_t>(count));
  for (int layer = 0; static_cast<int>(cloud.size()) < count; ++layer) {
    std::iota(sites.begin(), sites.end(), 0);
    for (std::size_t i = sites.size() - 1; i > 0; --i) std::swap(sites[i], sites[random.below(i + 1)]);
    const int here = std::min(per_layer, count - static_cast<int>(cloud.size()));
    for (int k = 0; k < here; ++k) {
      const int ix = sites[static_cast<std::size_t>(k)] % nx, iy = sites[static_cast<std::size_t>(k)] / nx;
      const Eigen::Vector3d site(region.x_min + (ix + 0.5) * wx + jitter_x * (2.0 * random.uniform() - 1.0),
                                 region.y_min + (iy + 0.5) * wy + jitter_y * (2.0 * random.uniform() - 1.0),
                                 region.z_min + (layer + 0.5) * pitch +
                                     jitter_z * (2.0 * random.uniform() - 1.0));
      ClumpPose pose;
      pose.orientation = random.orientation();
      pose.position = site - pose.orientation * clump.enclosing_centre;
      cloud.push_back(pose);
    }
  }
  // Along x where the engine's threads will share the clumps (parallel_sizes.h): they split them
  // by index, so each then gets a slab of the box across its full height, the same for its contact
  // rows and its bodies, with an equal part of the denser lower layers. A clump falls nearly
  // straight, so the settled specimen keeps the order. Layer by layer, a thread's bodies and
  // contact rows had differed, and each waited for cache lines the other had written (a line takes
  // about 0.2 us from one core of this machine to the other). dem-bench's packing with its clumps
  // added again in x order ran a median 1.10 times as fast on two threads as in layer order (24
  // alternated runs, 0.88-1.26), and 0.98-0.99 times on one (2026-12-24; clump-order-bench). A
  // smaller cloud runs on one thread and keeps the order it was drawn in, and with it its numbers.
  if (count >= min_parallel_bodies)
    std::stable_sort(cloud.begin(), cloud.end(),
                     [](const ClumpPose& a, const ClumpPose& b) { return a.position.x() < b.position.x(); });
  return cloud;
}

}  // namespace ballast::dem
