#include "ballast/dem/control/tilt_seat.h"

#include <cmath>
#include <stdexcept>

namespace ballast::dem {

Vec3 tilt_of(const WallGroup& g) {
  const Eigen::AngleAxisd turn(g.orientation);
  const Vec3 rotation = turn.angle() * turn.axis();
  const Vec3& a = g.seat ? g.seat->axis : Vec3::UnitZ();
  return rotation - a.dot(rotation) * a;
}

Vec3 tilt_rate(const WallGroup& g, double dt) {
  if (!g.seat) throw std::logic_error("tilt_rate: group '" + g.name + "' has no tilt seat");
  const TiltSeat& seat = *g.seat;
  const Vec3 moment = g.moment - seat.axis.dot(g.moment) * seat.axis;
  const double spring = 1.0 / seat.compliance;
  Vec3 w = seat.gain * (moment - spring * tilt_of(g)) / ((g.rotational_stiffness + spring) * dt);
  if (const double rate = w.norm(); rate > seat.max_rate) w *= seat.max_rate / rate;
  return w;
}

void validate(const TiltSeat& seat) {
  if (!(seat.compliance > 0) || !std::isfinite(seat.compliance))
    throw std::invalid_argument("tilt seat: compliance must be > 0 rad/(N m)");
  if (std::abs(seat.axis.norm() - 1) > 1e-9) throw std::invalid_argument("tilt seat: axis must be a unit vector");
  if (!(seat.gain > 0 && seat.gain < 2.0 / 3.0)) throw std::invalid_argument("tilt seat: gain must lie in (0, 2/3)");
  if (!(seat.max_rate > 0)) throw std::invalid_argument("tilt seat: max_rate must be > 0 rad/s");
}

}  // namespace ballast::dem
