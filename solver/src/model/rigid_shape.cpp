#include "ballast/dem/model/rigid_shape.h"

#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace ballast::dem {

RigidShape rigid_shape(std::span<const Vec3> centres, std::span<const double> radii, double density) {
  if (centres.empty()) throw std::invalid_argument("a clump needs at least one sphere");
  if (centres.size() != radii.size())
    throw std::invalid_argument("a clump needs one radius per sphere centre");
  if (!(density > 0)) throw std::invalid_argument("clump density must be > 0");
  RigidShape s;
  std::vector<double> masses(radii.size());
  for (std::size_t k = 0; k < radii.size(); ++k) {
    if (!(radii[k] > 0))
      throw std::invalid_argument("clump sphere " + std::to_string(k) + " has radius <= 0");
    masses[k] = density * 4.0 / 3.0 * std::numbers::pi * radii[k] * radii[k] * radii[k];
    s.mass += masses[k];
    s.centre_of_mass += masses[k] * centres[k];
  }
  s.centre_of_mass /= s.mass;
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const Vec3 d = centres[k] - s.centre_of_mass;
    s.inertia += masses[k] * (0.4 * radii[k] * radii[k] * identity + d.squaredNorm() * identity -
                              d * d.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(s.inertia);
  s.principal_inertia = eig.eigenvalues();
  s.principal_axes = eig.eigenvectors();
  // A reflection is not a rotation: turning it into a quaternion would silently mirror the clump
  // (the YADE bug of issue 167).
  if (s.principal_axes.determinant() < 0) s.principal_axes.col(2) *= -1.0;
  s.body_offsets.reserve(centres.size());
  for (const Vec3& c : centres) s.body_offsets.push_back(s.principal_axes.transpose() * (c - s.centre_of_mass));
  return s;
}

}  // namespace ballast::dem
