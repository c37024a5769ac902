#pragma once
// Every rigid body of the scene (a lone sphere is a clump of one), one array per field.
// Orientation maps the body (principal) frame to the world; angular momentum is kept in the world
// frame, so a torque-free body keeps it exactly.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "ballast/dem/contact_law.h"

namespace ballast::dem {

using Quat = Eigen::Quaterniond;

struct Clumps {
  std::vector<Vec3> position;          // m, centre of mass
  std::vector<Vec3> velocity;          // m/s, at the half step (leap-frog)
  std::vector<Quat> orientation;       // body -> world, unit
  std::vector<Vec3> angular_momentum;  // kg m2/s, world frame, half step
  std::vector<Vec3> angular_velocity;  // rad/s, world frame, derived from the two above
  std::vector<Vec3> principal_inertia; // kg m2, body frame
  std::vector<Vec3> inverse_inertia;   // 1/(kg m2), 1 / principal_inertia, for the integrator
  std::vector<double> mass;            // kg
  std::vector<std::uint32_t> first_sphere, sphere_count;  // members are contiguous in Spheres
  // A non-dynamic clump moves with its prescribed velocity and angular velocity, whatever the forces.
  std::vector<std::uint8_t> dynamic;
  // The last step's resultant on the body (contacts and gravity, before numerical damping).
  std::vector<Vec3> force;             // N
  std::vector<Vec3> torque;            // N m, about the centre of mass

  std::size_t size() const { return mass.size(); }
};

}  // namespace ballast::dem
