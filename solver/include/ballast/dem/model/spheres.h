#pragma once
// Every sphere of the scene, one array per field: the contact loop reads a few fields of many
// spheres, so keeping each field contiguous keeps its cache lines full.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ballast/dem/contact_law.h"

namespace ballast::dem {

struct Spheres {
  // Kinematics, rewritten from the owning clump after every step (YADE's Clump::moveMembers).
  std::vector<Vec3> position;          // m
  std::vector<Vec3> velocity;          // m/s, rigid-body velocity of the clump at the centre
  std::vector<Vec3> angular_velocity;  // rad/s, the clump's
  // Constant per sphere.
  std::vector<double> radius;          // m
  std::vector<double> inverse_mass;    // 1/kg of the owning clump; 0 when the clump is not dynamic
  std::vector<std::uint32_t> clump;    // owning clump
  std::vector<std::uint32_t> material; // index into the scene's materials
  std::vector<std::uint32_t> species;  // (material, radius) class; selects pair constants
  std::vector<Vec3> body_offset;       // m, centre in the clump's principal frame

  std::size_t size() const { return radius.size(); }
};

}  // namespace ballast::dem
