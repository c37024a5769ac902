#pragma once
// Where a sphere stands against a one-sided rectangular wall: on the face the contact normal is the
// wall's, beyond an edge it points from the nearest edge point to the sphere centre.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ballast/dem/contact_law.h"

namespace ballast::dem {

// A wall at its current place, with the velocity of its group at the wall's centre and the group's
// angular velocity (zero unless it tilts).
struct PlacedWall {
  Vec3 centre, normal, u, v;
  double half_u, half_v;
  Vec3 velocity;
  std::uint32_t material;
  Vec3 angular_velocity = Vec3::Zero();
};

inline Vec3 wall_velocity_at(const PlacedWall& w, const Vec3& point) {
  return w.velocity + w.angular_velocity.cross(point - w.centre);
}

struct WallGap {
  double overlap;   // m, r - distance
  Vec3 normal;      // from the wall to the sphere centre
  double distance;  // m, from the contact point to the sphere centre
  bool valid;       // false for a sphere wholly behind the face or exactly on an edge
};

inline WallGap wall_gap(const PlacedWall& w, const Vec3& x, double r) {
  const Vec3 rel = x - w.centre;
  const double a = rel.dot(w.u), b = rel.dot(w.v), h = rel.dot(w.normal);
  if (std::abs(a) <= w.half_u && std::abs(b) <= w.half_v) return {r - h, w.normal, h, h > -r};
  const Vec3 e = rel - std::clamp(a, -w.half_u, w.half_u) * w.u - std::clamp(b, -w.half_v, w.half_v) * w.v;
  const double dist = e.norm();
  return {r - dist, dist > 0 ? Vec3(e / dist) : Vec3(w.normal), dist, dist > 0};
}

}  // namespace ballast::dem
