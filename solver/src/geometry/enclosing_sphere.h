#pragma once
#include <span>
#include <vector>

#include <Eigen/Core>

namespace ballast::dem {

struct EnclosingSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
};

// The smallest sphere containing all given spheres (CGAL Min_sphere_of_spheres_d).
EnclosingSphere minimal_enclosing_sphere(std::span<const Eigen::Vector3d> centres,
                                         std::span<const double> radii);

}  // namespace ballast::dem
