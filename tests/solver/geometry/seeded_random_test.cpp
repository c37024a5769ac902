#include "ballast/dem/geometry/seeded_random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ballast::dem {
namespace {

TEST(GeometryRandom, SameSeedSameSequence) {
  SeededRandom a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  EXPECT_NE(SeededRandom(42).uniform(), c.uniform());
}

// Uniform on SO(3): a rotated fixed axis is uniform on the sphere (mean 0, <z^2> = 1/3), and the
// rotation angle theta has the Haar distribution P(theta <= t) = (t - sin t) / pi, which is
// (pi/2 - 1)/pi = 0.18169 at t = pi/2. With n = 200000 the standard errors are about 0.0013 and 0.0009;
// tolerances are five of them.
TEST(GeometryRandom, OrientationsAreUniformOnSO3) {
  SeededRandom random(7);
  const int n = 200000;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double mean_z2 = 0, below_half_pi = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Quaterniond q = random.orientation();
    ASSERT_NEAR(q.norm(), 1.0, 1e-12);
    const Eigen::Vector3d axis = q * Eigen::Vector3d::UnitZ();
    mean += axis / n;
    mean_z2 += axis.z() * axis.z() / n;
    const double angle = 2.0 * std::acos(std::min(1.0, std::abs(q.w())));
    below_half_pi += (angle <= std::numbers::pi / 2) ? 1.0 / n : 0.0;
  }
  EXPECT_LT(mean.norm(), 5 * 0.0013 * std::sqrt(3.0));
  EXPECT_NEAR(mean_z2, 1.0 / 3.0, 5 * 0.0007);
  EXPECT_NEAR(below_half_pi, (std::numbers::pi / 2 - 1) / std::numbers::pi, 5 * 0.0009);
}

TEST(GeometryRandom, BelowStaysInRange) {
  SeededRandom random(1);
  for (int i = 0; i < 1000; ++i) EXPECT_LT(random.below(7), 7u);
}

}  // namespace
}  // namespace ballast::dem
