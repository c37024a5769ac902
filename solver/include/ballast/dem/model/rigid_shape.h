#pragma once
// Mass properties of a clump of spheres: mass, centre of mass, inertia tensor from the parallel-axis
// sum (exact for members that do not overlap, as YADE computes it by default) and its principal frame.
#include <span>
#include <vector>

#include <Eigen/Core>

#include "ballast/dem/contact_law.h"

namespace ballast::dem {

struct RigidShape {
  double mass = 0;                                     // kg
  Vec3 centre_of_mass = Vec3::Zero();                  // m, in the frame the members were given in
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   // kg m2, about the centre of mass, that frame
  Vec3 principal_inertia = Vec3::Zero();               // kg m2, ascending
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  // columns, right-handed (det +1)
  std::vector<Vec3> body_offsets;                      // m, member centres in the principal frame
};

// Throws std::invalid_argument for no members, sizes that differ, a radius or density <= 0.
RigidShape rigid_shape(std::span<const Vec3> centres, std::span<const double> radii, double density);

}  // namespace ballast::dem
