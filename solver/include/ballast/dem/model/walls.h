#pragma once
// Walls are one-sided rectangles (a plane when the half extents are infinite) grouped into rigid
// frames that move together: the floor, a loading plate, each half of the shear box. A group moves
// with a velocity that either stays as set or comes, every step, from a driver (a force servo).
// A group on a tilt seat also turns about its pivot (control/tilt_seat.h).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/dem/contact_law.h"

namespace ballast::dem {

inline constexpr double unbounded = std::numeric_limits<double>::infinity();

// Unaligned, so that WallGroup has one layout in the engine (built for this machine's vector units,
// which align a quaternion to 32 bytes) and in the programs that include this header without them.
using GroupTurn = Eigen::Quaternion<double, Eigen::DontAlign>;

struct Wall {
  Vec3 centre = Vec3::Zero();         // m, where the group's displacement is zero
  Vec3 normal = Vec3::UnitZ();        // unit, pointing to the side the spheres are on
  Vec3 u = Vec3::UnitX(), v = Vec3::UnitY();  // unit in-plane axes
  double half_u = unbounded, half_v = unbounded;  // m
  std::uint32_t material = 0;
  std::uint32_t group = 0;
};

struct WallGroup;

// A spherical seat with a spring: the group turns about `pivot`, about axes normal to `axis` only,
// until the moment of its contacts is balanced by the spring's (rotation angle / compliance).
struct TiltSeat {
  Vec3 pivot = Vec3::Zero();  // m, in the walls' coordinates (it moves with the group's displacement)
  Vec3 axis = Vec3::UnitZ();  // unit, the direction the group pushes along
  double compliance = 0;      // rad/(N m), of the spring; > 0
  double gain = 0.3;          // 1, share of the moment error corrected per step (see tilt_seat.h)
  double max_rate = 1;        // rad/s
  double reach = 0;           // m, farthest point of the group's walls from the pivot (set_tilt_seat sets it)
};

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
  // Groups on a seat only (zero, identity otherwise).
  std::optional<TiltSeat> seat;
  GroupTurn orientation = GroupTurn::Identity();  // since the walls were added
  Vec3 angular_velocity = Vec3::Zero();  // rad/s, used for the step being taken
  Vec3 moment = Vec3::Zero();            // N m, of the spheres' forces about the pivot
  double rotational_stiffness = 0;       // N m/rad, of its contacts about an axis normal to the seat's
  std::shared_ptr<WallDriver> driver;  // none: the velocity stays as set
  nlohmann::json saved_driver_state;   // from a snapshot, for a driver attached after loading
};

// Where a wall is now.
inline Vec3 current_centre(const Wall& w, const WallGroup& g) { return w.centre + g.displacement; }

}  // namespace ballast::dem
