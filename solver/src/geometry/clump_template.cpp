#include "ballast/dem/geometry/clump_template.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "enclosing_sphere.h"
#include "template_checks.h"

namespace ballast::dem {
namespace {

Eigen::Vector3d to_vector(const Sphere& s) { return {s.centre[0], s.centre[1], s.centre[2]}; }

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// Unit density: the material is chosen later, per ballast type.
Eigen::Matrix3d inertia_about(std::span<const Sphere> spheres, const Eigen::Vector3d& origin) {
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const Sphere& s : spheres) {
    const double m = sphere_volume(s.radius);
    const Eigen::Vector3d d = to_vector(s) - origin;
    inertia += m * (0.4 * s.radius * s.radius + d.squaredNorm()) * Eigen::Matrix3d::Identity() -
               m * d * d.transpose();
  }
  return inertia;
}

// Farthest pair of surface points: for balls i, j it is |c_i - c_j| + r_i + r_j (i = j gives 2 r_i).
double longest_axis(std::span<const Sphere> spheres) {
  double longest = 0;
  for (std::size_t i = 0; i < spheres.size(); ++i)
    for (std::size_t j = i; j < spheres.size(); ++j)
      longest = std::max(longest, (to_vector(spheres[i]) - to_vector(spheres[j])).norm() +
                                      spheres[i].radius + spheres[j].radius);
  return longest;
}

}  // namespace

ClumpTemplate build_clump_template(std::span<const Sphere> spheres, const TemplateChecks& checks) {
  check_template(spheres, checks);

  ClumpTemplate t;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (const Sphere& s : spheres) {
    t.volume += sphere_volume(s.radius);
    first_moment += sphere_volume(s.radius) * to_vector(s);
  }
  t.centre_of_mass = first_moment / t.volume;

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia_about(spheres, t.centre_of_mass));
  t.principal_moments_per_density = eig.eigenvalues();
  t.rotation = eig.eigenvectors();
  if (t.rotation.determinant() < 0) t.rotation.col(2) *= -1;

  for (const Sphere& s : spheres) {
    t.centres.push_back(t.rotation.transpose() * (to_vector(s) - t.centre_of_mass));
    t.radii.push_back(s.radius);
  }
  const EnclosingSphere enclosing = minimal_enclosing_sphere(t.centres, t.radii);
  t.enclosing_centre = enclosing.centre;
  t.enclosing_radius = enclosing.radius;
  t.longest_axis = longest_axis(spheres);
  return t;
}

}  // namespace ballast::dem
