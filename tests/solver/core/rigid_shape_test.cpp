// Clump mass properties against the analytic parallel-axis sum.
#include "ballast/dem/model/rigid_shape.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace ballast::dem {
namespace {

double sphere_mass(double r, double rho) { return rho * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

TEST(SolverRigidShape, DumbbellHasTheParallelAxisInertia) {
  // Two spheres on the x axis: about x only the spheres' own 2/5 m r^2; about y and z also
  // m1 d1^2 + m2 d2^2 with d the distances to the centre of mass.
  const double rho = 2000, r1 = 0.01, r2 = 0.005;
  const Vec3 centres[] = {Vec3(0, 0, 0), Vec3(0.015, 0, 0)};
  const double radii[] = {r1, r2};
  const RigidShape s = rigid_shape(centres, radii, rho);
  const double m1 = sphere_mass(r1, rho), m2 = sphere_mass(r2, rho);
  const double x_com = m2 * 0.015 / (m1 + m2);
  const double own = 0.4 * (m1 * r1 * r1 + m2 * r2 * r2);
  const double transfer = m1 * x_com * x_com + m2 * (0.015 - x_com) * (0.015 - x_com);
  EXPECT_NEAR(s.mass, m1 + m2, 1e-15);
  EXPECT_NEAR(s.centre_of_mass.x(), x_com, 1e-15);
  EXPECT_NEAR(s.principal_inertia[0], own, 1e-12 * own);
  EXPECT_NEAR(s.principal_inertia[1], own + transfer, 1e-12 * (own + transfer));
  EXPECT_NEAR(s.principal_inertia[2], own + transfer, 1e-12 * (own + transfer));
}

TEST(SolverRigidShape, PaperClumpInertiaIsTheParallelAxisSum) {
  // config/paper.json: radii 7, 5.8, 5 mm; research/dem-engines.md 5.2 gives the masses
  // 4.055 + 2.306 + 1.478 = 7.838 g at rho = 2822.
  const Vec3 centres[] = {Vec3(0, 0, 0), Vec3(12.8e-3, 0, 0), Vec3(7.46875e-3, 9.392433e-3, 0)};
  const double radii[] = {7e-3, 5.8e-3, 5e-3};
  const RigidShape s = rigid_shape(centres, radii, 2822.0);
  EXPECT_NEAR(s.mass, 7.838e-3, 1e-6);
  // Independent sum, component by component: I_ab = sum m (2/5 r^2 delta_ab + |d|^2 delta_ab - d_a d_b).
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const double m = sphere_mass(radii[k], 2822.0);
    const Vec3 d = centres[k] - s.centre_of_mass;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        expected(a, b) += m * ((a == b ? 0.4 * radii[k] * radii[k] + d.squaredNorm() : 0.0) - d[a] * d[b]);
  }
  EXPECT_LT((s.inertia - expected).norm(), 1e-12 * expected.norm());
  // The principal frame diagonalises it and is a rotation, not a reflection.
  const Eigen::Matrix3d back = s.principal_axes * s.principal_inertia.asDiagonal() * s.principal_axes.transpose();
  EXPECT_LT((back - expected).norm(), 1e-12 * expected.norm());
  EXPECT_NEAR(s.principal_axes.determinant(), 1.0, 1e-12);
  // A planar body: I_max = I_min + I_mid (perpendicular-axis theorem applies to the transfer terms,
  // not the spheres' own 2/5 m r^2, which appear in all three).
  const double own = 0.4 * (sphere_mass(7e-3, 2822) * 49e-6 + sphere_mass(5.8e-3, 2822) * 33.64e-6 +
                            sphere_mass(5e-3, 2822) * 25e-6);
  EXPECT_NEAR(s.principal_inertia[2] - own, (s.principal_inertia[0] - own) + (s.principal_inertia[1] - own),
              1e-12 * s.principal_inertia[2]);
  // Body offsets reproduce the members.
  for (int k = 0; k < 3; ++k)
    EXPECT_LT((s.centre_of_mass + s.principal_axes * s.body_offsets[k] - centres[k]).norm(), 1e-15);
}

TEST(SolverRigidShape, RejectsBadInput) {
  const Vec3 c[] = {Vec3::Zero()};
  const double bad[] = {0.0};
  const double good[] = {1e-3};
  EXPECT_THROW(rigid_shape(c, bad, 1000), std::invalid_argument);
  EXPECT_THROW(rigid_shape(c, good, 0), std::invalid_argument);
  EXPECT_THROW(rigid_shape({}, {}, 1000), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::dem
