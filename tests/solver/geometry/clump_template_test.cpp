#include "ballast/dem/geometry/clump_template.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "paper_clump.h"

namespace ballast::dem {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::paper_clump;

const double kCalciteDensity = 2822.2;  // kg/m3, the paper's Sect. 2 (water displacement)

TEST(GeometryTemplate, PaperClumpRadiiAndPairwiseDistances) {
  const ClumpTemplate t = build_clump_template(paper_clump());
  ASSERT_EQ(t.radii.size(), 3u);
  EXPECT_DOUBLE_EQ(t.radii[0], 7.0e-3);
  EXPECT_DOUBLE_EQ(t.radii[1], 5.8e-3);
  EXPECT_DOUBLE_EQ(t.radii[2], 5.0e-3);
  // Touching pairwise (paper): distances are the sums of radii, to the 1e-9 m rounding of C.
  EXPECT_NEAR((t.centres[0] - t.centres[1]).norm(), 12.8e-3, 2e-9);
  EXPECT_NEAR((t.centres[0] - t.centres[2]).norm(), 12.0e-3, 2e-9);
  EXPECT_NEAR((t.centres[1] - t.centres[2]).norm(), 10.8e-3, 2e-9);
}

TEST(GeometryTemplate, PaperClumpLongestAxisVolumeAndMass) {
  const ClumpTemplate t = build_clump_template(paper_clump());
  EXPECT_NEAR(t.longest_axis, 25.6e-3, 1e-12);  // paper, Sect. 3.1: 7 + 12.8 + 5.8 mm
  // 4/3 pi (7^3 + 5.8^3 + 5^3) mm3 = 2.77764e-6 m3 (the brief's 2.7777e-6, to its 5 digits)
  EXPECT_NEAR(t.volume, 4.0 / 3.0 * std::numbers::pi * 663.112e-9, 1e-18);
  EXPECT_NEAR(t.volume, 2.7777e-6, 1e-10);
  EXPECT_NEAR(t.mass(kCalciteDensity), 7.83905e-3, 1e-8);  // 2822.2 kg/m3 x volume
}

// Expected inertia about the centre of mass, configured axes, unit density: solid spheres
// (2/5 m r^2) plus the parallel-axis terms, evaluated by hand (Python) from the paper's centres.
TEST(GeometryTemplate, PaperClumpInertiaAndPrincipalAxes) {
  const ClumpTemplate t = build_clump_template(paper_clump());
  EXPECT_NEAR(t.centre_of_mass.x(), 5.174129483e-3, 1e-12);
  EXPECT_NEAR(t.centre_of_mass.y(), 1.770521609e-3, 1e-12);
  EXPECT_NEAR(t.centre_of_mass.z(), 0.0, 1e-15);

  const Eigen::Matrix3d configured = t.rotation * t.principal_moments_per_density.asDiagonal() *
                                     t.rotation.transpose();
  const double tol = 1e-6 * 1.7e-10;
  EXPECT_NEAR(configured(0, 0), 8.187729182e-11, tol);
  EXPECT_NEAR(configured(1, 1), 1.331431082e-10, tol);
  EXPECT_NEAR(configured(2, 2), 1.706266502e-10, tol);
  EXPECT_NEAR(configured(0, 1), -1.128463718e-11, tol);
  EXPECT_NEAR(configured(0, 2), 0.0, tol);
  EXPECT_NEAR(configured(1, 2), 0.0, tol);

  EXPECT_NEAR(t.principal_moments_per_density[0], 7.950325411e-11, tol);
  EXPECT_NEAR(t.principal_moments_per_density[1], 1.355171459e-10, tol);
  EXPECT_NEAR(t.principal_moments_per_density[2], 1.706266502e-10, tol);
  // Plane figure: the largest axis is the plane's normal, and I3 = I1 + I2 - sum 2/5 m r^2.
  EXPECT_NEAR(std::abs(t.rotation.col(2).z()), 1.0, 1e-12);
  EXPECT_NEAR(t.principal_moments_per_density[2],
              t.principal_moments_per_density[0] + t.principal_moments_per_density[1] - 4.439374975e-11, tol);
  EXPECT_NEAR(t.rotation.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(t.principal_moments(kCalciteDensity)[2], kCalciteDensity * 1.706266502e-10, 2822.2 * tol);
}

TEST(GeometryTemplate, BodyFrameIsCentredAndPrincipal) {
  const ClumpTemplate t = build_clump_template(paper_clump());
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < t.radii.size(); ++i) {
    const double m = std::pow(t.radii[i], 3);  // proportional to the mass
    first_moment += m * t.centres[i];
    const Eigen::Vector3d& d = t.centres[i];
    inertia += m * ((0.4 * t.radii[i] * t.radii[i] + d.squaredNorm()) * Eigen::Matrix3d::Identity() -
                    d * d.transpose());
  }
  EXPECT_LT(first_moment.norm(), 1e-20);
  EXPECT_NEAR(inertia(0, 1), 0.0, 1e-18);
  EXPECT_NEAR(inertia(0, 2), 0.0, 1e-18);
  EXPECT_NEAR(inertia(1, 2), 0.0, 1e-18);
}

// Expected enclosing sphere: no sphere on two of the three spheres contains the third, so the
// minimal one touches all three from outside; its radius, 12.993558733 mm, was found by minimising
// max_i |x - c_i| + r_i over the plane with a pattern search (Python, to 1e-12 mm).
TEST(GeometryTemplate, PaperClumpEnclosingSphereTouchesAllThree) {
  const ClumpTemplate t = build_clump_template(paper_clump());
  EXPECT_NEAR(t.enclosing_radius, 12.993558733e-3, 1e-12);
  for (std::size_t i = 0; i < t.radii.size(); ++i)
    EXPECT_NEAR((t.centres[i] - t.enclosing_centre).norm() + t.radii[i], t.enclosing_radius, 1e-12);
  // Configured frame: the search put the centre at (5.781853869, 1.578895858, 0) mm.
  const Eigen::Vector3d configured = t.centre_of_mass + t.rotation * t.enclosing_centre;
  EXPECT_NEAR(configured.x(), 5.781853869e-3, 1e-11);
  EXPECT_NEAR(configured.y(), 1.578895858e-3, 1e-11);
  EXPECT_NEAR(configured.z(), 0.0, 1e-15);
}

TEST(GeometryTemplate, OverlappingSpheresAreRejectedWithNamesAndAmount) {
  std::vector<Sphere> spheres = paper_clump();
  spheres[1].centre[0] = 12.3e-3;  // 0.5 mm into sphere [0]
  try {
    build_clump_template(spheres);
    FAIL() << "overlapping template accepted";
  } catch (const TemplateError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("sphere [0]"), HasSubstr("sphere [1]"),
                                HasSubstr("overlap by 0.5 mm")));
  }
}

TEST(GeometryTemplate, OverlapWithinToleranceIsAccepted) {
  std::vector<Sphere> spheres = paper_clump();
  spheres[1].centre[0] = 12.8e-3 - 0.5e-6;  // half the default micrometre
  EXPECT_NO_THROW(build_clump_template(spheres));
  EXPECT_THROW(build_clump_template(spheres, TemplateChecks{.touch_tolerance = 0.1e-6}), TemplateError);
}

TEST(GeometryTemplate, DetachedSphereIsRejectedWithNameAndGap) {
  std::vector<Sphere> spheres = paper_clump();
  spheres[2].centre = {0.0, 50.0e-3, 0.0};  // 38 mm gap to sphere [0], farther from [1]
  try {
    build_clump_template(spheres);
    FAIL() << "template with a detached sphere accepted";
  } catch (const TemplateError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("sphere [2]"), HasSubstr("38 mm apart"), HasSubstr("sphere [0]")));
  }
}

TEST(GeometryTemplate, NonPositiveRadiusAndEmptyTemplateAreRejected) {
  std::vector<Sphere> spheres = paper_clump();
  spheres[1].radius = 0;
  EXPECT_THROW(build_clump_template(spheres), TemplateError);
  EXPECT_THROW(build_clump_template(std::vector<Sphere>{}), TemplateError);
}

TEST(GeometryTemplate, SingleSphereIsItsOwnEnclosingSphere) {
  const ClumpTemplate t = build_clump_template(std::vector<Sphere>{{{1.0, 2.0, 3.0}, 0.01}});
  EXPECT_NEAR(t.enclosing_radius, 0.01, 1e-15);
  EXPECT_NEAR(t.longest_axis, 0.02, 1e-15);
  EXPECT_NEAR(t.centres[0].norm(), 0.0, 1e-15);
  // Solid sphere: I = 2/5 m r^2 with m = 4/3 pi r^3 (unit density).
  const double expected = 0.4 * 4.0 / 3.0 * std::numbers::pi * 1e-6 * 1e-4;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.principal_moments_per_density[k], expected, 1e-9 * expected);
}

}  // namespace
}  // namespace ballast::dem
