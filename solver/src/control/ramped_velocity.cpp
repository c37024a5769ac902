#include "ballast/dem/control/ramped_velocity.h"

#include <stdexcept>

namespace ballast::dem {

VelocityRamp VelocityRamp::covering(const Vec3& direction, double path, double speed, double start, double ramp) {
  if (!(speed > 0) || !(path > 0) || !(ramp >= 0)) throw std::invalid_argument("velocity ramp: needs path, speed > 0, ramp >= 0");
  if (ramp * speed / 2 > path) throw std::invalid_argument("velocity ramp: the path ends before the ramp does");
  // The ramp covers half of what the same time at full speed would.
  return {direction.normalized(), speed, start, ramp, start + ramp / 2 + path / speed};
}

Vec3 VelocityRamp::velocity(double time) const {
  if (time < start || time >= stop) return Vec3::Zero();
  const double share = ramp > 0 && time < start + ramp ? (time - start) / ramp : 1.0;
  return share * speed * direction;
}

RampedVelocity::RampedVelocity(const VelocityRamp& profile) : profile_(profile) {
  if (!(profile_.stop >= profile_.start)) throw std::invalid_argument("velocity ramp: stop before start");
}

}  // namespace ballast::dem
