#include "ballast/dem/geometry/loose_cloud.h"
#include "ballast/dem/parallel_sizes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "paper_clump.h"

namespace ballast::dem {
namespace {

struct WorldSphere {
  Eigen::Vector3d centre;
  double radius;
  int clump;
};

std::vector<WorldSphere> world_spheres(const ClumpTemplate& t, const std::vector<ClumpPose>& cloud) {
  std::vector<WorldSphere> spheres;
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    const auto centres = sphere_centres(t, cloud[k]);
    for (std::size_t i = 0; i < centres.size(); ++i)
      spheres.push_back({centres[i], t.radii[i], static_cast<int>(k)});
  }
  return spheres;
}

// The paper's box footprint (300 x 300 mm) and specimen (3317 Calcite clumps, see clump_count_test).
const CloudRegion kPaperRegion{.x_min = 0, .x_max = 0.3, .y_min = 0, .y_max = 0.3, .z_min = 0.2};

TEST(GeometryCloud, PaperCloudHasNoOverlapsAndStaysInsideTheRegion) {
  const ClumpTemplate t = build_clump_template(testing::paper_clump());
  const auto cloud = loose_cloud(t, 3317, kPaperRegion, 1);
  ASSERT_EQ(cloud.size(), 3317u);
  const auto spheres = world_spheres(t, cloud);
  for (const WorldSphere& s : spheres) {
    EXPECT_GE(s.centre.x() - s.radius, kPaperRegion.x_min);
    EXPECT_LE(s.centre.x() + s.radius, kPaperRegion.x_max);
    EXPECT_GE(s.centre.y() - s.radius, kPaperRegion.y_min);
    EXPECT_LE(s.centre.y() + s.radius, kPaperRegion.y_max);
    EXPECT_GE(s.centre.z() - s.radius, kPaperRegion.z_min);
  }
  int overlaps = 0;
  for (std::size_t i = 0; i < spheres.size(); ++i)
    for (std::size_t j = i + 1; j < spheres.size(); ++j)
      if (spheres[i].clump != spheres[j].clump &&
          (spheres[i].centre - spheres[j].centre).squaredNorm() <
              std::pow(spheres[i].radius + spheres[j].radius, 2))
        ++overlaps;
  EXPECT_EQ(overlaps, 0);
}

TEST(GeometryCloud, PosesKeepTheTemplateRigid) {
  const ClumpTemplate t = build_clump_template(testing::paper_clump());
  for (const ClumpPose& pose : loose_cloud(t, 50, kPaperRegion, 3)) {
    const auto c = sphere_centres(t, pose);
    EXPECT_NEAR((c[0] - c[1]).norm(), 12.8e-3, 2e-9);
    EXPECT_NEAR((c[0] - c[2]).norm(), 12.0e-3, 2e-9);
    EXPECT_NEAR(pose.orientation.norm(), 1.0, 1e-12);
  }
}

TEST(GeometryCloud, SameSeedSameCloudOtherSeedOtherCloud) {
  const ClumpTemplate t = build_clump_template(testing::paper_clump());
  const auto a = loose_cloud(t, 400, kPaperRegion, 11), b = loose_cloud(t, 400, kPaperRegion, 11);
  const auto c = loose_cloud(t, 400, kPaperRegion, 12);
  double max_diff = 0, max_other = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    max_diff = std::max(max_diff, (a[k].position - b[k].position).norm() +
                                      a[k].orientation.angularDistance(b[k].orientation));
    max_other = std::max(max_other, (a[k].position - c[k].position).norm());
  }
  EXPECT_EQ(max_diff, 0.0);
  EXPECT_GT(max_other, 1e-3);
}

// Orientations are drawn uniformly on SO(3) (see seeded_random_test); here only that the cloud uses
// them: over 3317 clumps the mean of a rotated body axis is near 0 (standard error 0.01 per component).
TEST(GeometryCloud, OrientationsAreSpread) {
  const ClumpTemplate t = build_clump_template(testing::paper_clump());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  const auto cloud = loose_cloud(t, 3317, kPaperRegion, 5);
  for (const ClumpPose& pose : cloud) mean += pose.orientation * Eigen::Vector3d::UnitX() / cloud.size();
  EXPECT_LT(mean.norm(), 0.06);
}

// Threads split the engine's clumps by index, so a cloud they will share comes in order of x (one
// slab of the box each); a smaller one keeps the order it was drawn in, layer by layer, at random
// sites within a layer (loose_cloud.cpp).
TEST(GeometryCloud, ACloudThreadsWillShareComesInOrderOfX) {
  const ClumpTemplate t = build_clump_template(testing::paper_clump());
  const auto x_order = [](const ClumpPose& a, const ClumpPose& b) { return a.position.x() < b.position.x(); };
  const auto shared = loose_cloud(t, min_parallel_bodies, kPaperRegion, 7);
  EXPECT_TRUE(std::is_sorted(shared.begin(), shared.end(), x_order));
  const auto alone = loose_cloud(t, min_parallel_bodies - 1, kPaperRegion, 7);
  EXPECT_FALSE(std::is_sorted(alone.begin(), alone.end(), x_order));
  // Layer by layer: from one clump to the next, z never falls by more than a layer's own spread (a
  // layer is one pitch, about two enclosing radii, high; in order of x, z falls by up to the cloud's
  // height).
  for (std::size_t k = 1; k < alone.size(); ++k)
    ASSERT_LE(alone[k - 1].position.z(), alone[k].position.z() + 0.03) << k;
}

TEST(GeometryCloud, FootprintSmallerThanOneClumpIsRejected) {
  const ClumpTemplate t = build_clump_template(testing::paper_clump());
  CloudRegion narrow = kPaperRegion;
  narrow.x_max = 0.02;  // less than the 26 mm enclosing diameter
  EXPECT_THROW(loose_cloud(t, 10, narrow, 1), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::dem
