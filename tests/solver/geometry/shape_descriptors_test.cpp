#include "ballast/dem/geometry/shape_descriptors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "paper_clump.h"

namespace ballast::dem {
namespace {

const double pi = std::numbers::pi;

TEST(GeometryShape, SingleSphereIsPerfectlySpherical) {
  const double r = 0.01;
  const ShapeDescriptors d = describe_shape(build_clump_template(std::vector<Sphere>{{{0, 0, 0}, r}}));
  EXPECT_NEAR(d.long_extent, 2 * r, 1e-15);
  EXPECT_NEAR(d.elongation, 1.0, 1e-12);
  EXPECT_NEAR(d.flatness, 1.0, 1e-12);
  // Analytic: V = 4/3 pi r^3, A = 4 pi r^2, sphericity 1; the inscribed hull of 4000 points
  // falls short by about 2 pi / 4000 ~ 0.16% in area and 0.24% in volume.
  EXPECT_NEAR(d.hull_volume / (4.0 / 3.0 * pi * r * r * r), 1.0, 4e-3);
  EXPECT_NEAR(d.hull_area / (4.0 * pi * r * r), 1.0, 3e-3);
  EXPECT_NEAR(d.sphericity, 1.0, 1e-3);
  EXPECT_LE(d.sphericity, 1.0);
}

// Analytic: the hull of two touching equal spheres is a capsule with a cylinder of length 2r,
// V = 4/3 pi r^3 + 2 pi r^3, A = 4 pi r^2 + 4 pi r^2, sphericity 20^(2/3) / 8 = 0.92106.
TEST(GeometryShape, TwoTouchingSpheresFormACapsule) {
  const double r = 0.005;
  const ShapeDescriptors d =
      describe_shape(build_clump_template(std::vector<Sphere>{{{0, 0, 0}, r}, {{2 * r, 0, 0}, r}}));
  EXPECT_NEAR(d.long_extent, 4 * r, 1e-15);
  EXPECT_NEAR(d.intermediate_extent, 2 * r, 1e-15);
  EXPECT_NEAR(d.short_extent, 2 * r, 1e-15);
  EXPECT_NEAR(d.elongation, 0.5, 1e-12);
  EXPECT_NEAR(d.flatness, 1.0, 1e-12);
  EXPECT_NEAR(d.hull_volume / (10.0 / 3.0 * pi * r * r * r), 1.0, 4e-3);
  EXPECT_NEAR(d.hull_area / (8.0 * pi * r * r), 1.0, 3e-3);
  EXPECT_NEAR(d.sphericity, std::pow(20.0, 2.0 / 3.0) / 8.0, 2e-3);
}

// Expected extents from the principal axes of the configured inertia (hand computation, Python):
// 25.3258 mm along the axis of least inertia, 21.0888 mm in-plane across it, 14 mm (2 x 7 mm)
// along the plane's normal.
TEST(GeometryShape, PaperClumpDescriptors) {
  const ClumpTemplate t = build_clump_template(testing::paper_clump());
  const ShapeDescriptors d = describe_shape(t);
  EXPECT_NEAR(d.long_extent, 25.32581201e-3, 1e-10);
  EXPECT_NEAR(d.intermediate_extent, 21.08878997e-3, 1e-10);
  EXPECT_NEAR(d.short_extent, 14.0e-3, 1e-12);
  EXPECT_NEAR(d.elongation, 21.08878997 / 25.32581201, 1e-8);
  EXPECT_NEAR(d.flatness, 14.0 / 21.08878997, 1e-8);
  // The hull holds the clump; sphericity of any non-spherical body is below 1.
  EXPECT_GT(d.hull_volume, t.volume);
  EXPECT_LT(d.sphericity, 0.99);
  EXPECT_GT(d.sphericity, 0.7);
}

TEST(GeometryShape, FinerSamplingConvergesFromBelow) {
  const ClumpTemplate t = build_clump_template(testing::paper_clump());
  const ShapeDescriptors coarse = describe_shape(t, 500), fine = describe_shape(t, 8000);
  EXPECT_LT(coarse.hull_volume, fine.hull_volume);
  EXPECT_LT(coarse.hull_area, fine.hull_area);
  EXPECT_NEAR(coarse.sphericity, fine.sphericity, 5e-3);
}

}  // namespace
}  // namespace ballast::dem
