#pragma once
// How a group on a tilt seat (model/walls.h) turns each step: as the force servo moves a plate, by
// the share `gain` of the moment error divided by the rotational stiffness that opposes the turn,
//   w = gain (M - theta / compliance) / ((S + 1 / compliance) dt),   |w| <= max_rate,
// with M the moment of the contacts about the pivot and theta the tilt (both normal to the seat's
// axis), and S the contacts' rotational stiffness about an axis normal to it (half the sum of
// k_n |arm x n|^2 over the two such axes). Each step the error is multiplied by 1 - gain a, a the
// true stiffness over the assumed one: up to 3 with Hertz's tangent (1.5 k_n) on an axis twice as
// stiff as the mean, so any gain below 2/3 is stable; 0.3 leaves at most 0.9 of the error on the
// softest axis after one step. The seat is massless: the tilt is quasi-static, as a plate on a ball
// joint that the hydraulic arm holds by a spring.
#include "ballast/dem/model/walls.h"

namespace ballast::dem {

// rad, the group's rotation vector, its part normal to the seat's axis.
Vec3 tilt_of(const WallGroup& g);

// rad/s, the angular velocity for this step. Throws std::logic_error for a group without a seat.
Vec3 tilt_rate(const WallGroup& g, double dt);

// Throws std::invalid_argument naming the bad field.
void validate(const TiltSeat& seat);

}  // namespace ballast::dem
