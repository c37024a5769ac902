#pragma once
// A rigid clump of spheres as the engine uses it: body frame at the centre of mass, axes along the
// principal axes of inertia (so the body-frame inertia is diagonal), and the geometric facts the
// specimen generator needs. Built only through build_clump_template, which proves the geometry first.
#include <span>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ballast/config.h"

namespace ballast::dem {

// A template that fails a check; what() names the spheres (by their index in the configured list)
// and the amount by which they overlap or stand apart.
class TemplateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TemplateChecks {
  // m. Spheres may overlap by at most this much, and count as touching when their gap is at most this.
  // A micrometre is far above the rounding of coordinates given to 1e-6 mm (the paper's template
  // misses exact touching by about 1 nm) and far below any contact overlap the engine resolves.
  double touch_tolerance = 1e-6;
};

struct ClumpTemplate {
  std::vector<Eigen::Vector3d> centres;  // m, body frame
  std::vector<double> radii;             // m, same order as configured
  double volume = 0;                     // m3, sum of the spheres (proved not to overlap)
  // m5: principal moments of inertia divided by density, ascending, about the body axes.
  Eigen::Vector3d principal_moments_per_density = Eigen::Vector3d::Zero();
  // Where the body frame sits in the configured frame: x_configured = centre_of_mass + rotation x_body.
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  // m, configured frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();      // columns: principal axes, det +1
  // The smallest sphere that encloses all spheres (CGAL Min_sphere_of_spheres_d), body frame.
  Eigen::Vector3d enclosing_centre = Eigen::Vector3d::Zero();  // m
  double enclosing_radius = 0;                                 // m
  double longest_axis = 0;  // m, largest distance between two points of the clump's surface

  double mass(double density) const { return density * volume; }
  Eigen::Vector3d principal_moments(double density) const {
    return density * principal_moments_per_density;
  }
};

// Checks (overlap, connectedness, positive radii) and derives everything above. Throws TemplateError.
ClumpTemplate build_clump_template(std::span<const Sphere> spheres, const TemplateChecks& checks = {});

}  // namespace ballast::dem
