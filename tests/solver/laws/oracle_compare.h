#pragma once
// Row-by-row comparison of a replayed law against YADE's recorded history.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "yade_oracle.h"

namespace ballast::dem::oracle {

// The oracle's tolerance: 1e-6 relative to YADE's value. Components that are zero in exact
// arithmetic come out of YADE as rounding noise (1e-19 m overlaps at first touch, 1e-22 N shear
// across a frame rotation), so each quantity also gets an absolute floor of 1e-12 of its peak
// over the case.
constexpr double kRelative = 1e-6;
constexpr double kFloor = 1e-12;

struct Peaks {
  double overlap = 0, force = 0, stiffness = 0, radius = 0, increment = 0;
};

inline Peaks peaks(const Case& c) {
  Peaks p;
  for (const Row& r : c.rows) {
    p.overlap = std::max(p.overlap, std::abs(r.overlap));
    p.force = std::max({p.force, r.normal_force.norm(), r.shear_elastic.norm()});
    p.stiffness = std::max({p.stiffness, r.kn, r.ks});
    p.radius = std::max(p.radius, r.radius);
    p.increment = std::max(p.increment, r.shear_increment.norm());
  }
  return p;
}

inline ::testing::AssertionResult close(double got, double want, double peak) {
  const double tol = kRelative * std::abs(want) + kFloor * peak;
  if (std::abs(got - want) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << got << ", YADE " << want << ", |diff| "
                                       << std::abs(got - want) << " > " << tol;
}

inline ::testing::AssertionResult close(const Vec3& got, const Vec3& want, double peak) {
  const double tol = kRelative * want.norm() + kFloor * peak;
  if ((got - want).norm() <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got (" << got.transpose() << "), YADE (" << want.transpose()
                                       << "), |diff| " << (got - want).norm() << " > " << tol;
}

// Geometry and kinematics: the replay must see what YADE's ScGeom saw.
inline void expect_same_geometry(const Case& c, const std::vector<Replayed>& got) {
  ASSERT_EQ(got.size(), c.rows.size());
  const Peaks p = peaks(c);
  for (std::size_t k = 0; k < got.size(); ++k) {
    const Row& y = c.rows[k];
    const Replayed& r = got[k];
    SCOPED_TRACE(c.name + " step " + std::to_string(y.step));
    ASSERT_EQ(r.real, y.real);
    for (int b = 0; b < 2; ++b) ASSERT_TRUE(close(r.x[b], y.x[b], y.x[b].norm() + 1.0));
    if (!y.real) continue;
    ASSERT_TRUE(close(r.geometry.input.overlap, y.overlap, p.overlap));
    ASSERT_TRUE(close(r.geometry.input.normal, y.normal, 1.0));
    ASSERT_TRUE(close(r.geometry.input.shear_increment, y.shear_increment, p.increment));
  }
}

}  // namespace ballast::dem::oracle
