#pragma once
// Walls are one-sided rectangles (a plane when the half extents are infinite) grouped into rigid
// frames that move together: the floor, a loading plate, each half of the shear box. A group moves
// with a velocity that either stays as set or comes, every step, from a driver (a force servo).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/dem/contact_law.h"

namespace ballast::dem {

inline constexpr double unbounded = std::numeric_limits<double>::infinity();

struct Wall {
  Vec3 centre = Vec3::Zero();         // m, where the group's displacement is zero
  Vec3 normal = Vec3::UnitZ();        // unit, pointing to the side the spheres are on
  Vec3 u = Vec3::UnitX(), v = Vec3::UnitY();  // unit in-plane axes
  double half_u = unbounded, half_v = unbounded;  // m
  std::uint32_t material = 0;
  std::uint32_t group = 0;
};

struct WallGroup;

// Sets a group's velocity each step from what the contacts did to it in that step.
class WallDriver {
 public:
  virtual ~WallDriver() = default;
  // Called after the contact forces of the step are known and before anything moves.
  virtual Vec3 velocity(const WallGroup& group, double time, double dt) = 0;
  // State a restart needs (an integral term, a phase counter); stored in snapshots.
  virtual nlohmann::json save() const { return nlohmann::json::object(); }
  virtual void load(const nlohmann::json&) {}
};

struct WallGroup {
  std::string name;
  Vec3 displacement = Vec3::Zero();  // m, since the walls were added
  Vec3 velocity = Vec3::Zero();      // m/s, used for the step being taken
  // What the spheres did to the group in the last force evaluation.
  Vec3 force = Vec3::Zero();         // N, total force exerted by the spheres on the group
  double stiffness = 0;              // N/m, sum of the normal stiffnesses of its contacts
  std::size_t contacts = 0;          // contacts carrying force
  std::shared_ptr<WallDriver> driver;  // none: the velocity stays as set
  nlohmann::json saved_driver_state;   // from a snapshot, for a driver attached after loading
};

// Where a wall is now.
inline Vec3 current_centre(const Wall& w, const WallGroup& g) { return w.centre + g.displacement; }

}  // namespace ballast::dem
