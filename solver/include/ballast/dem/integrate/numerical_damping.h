#pragma once
// YADE's non-viscous ("Cundall") damping of NewtonIntegrator, for settling phases only: every
// Cartesian component is scaled by 1 - lambda sign(...) so that power is always removed.
#include "ballast/dem/contact_law.h"

namespace ballast::dem {

inline double sign_of(double x) { return static_cast<double>((x > 0) - (x < 0)); }

// NewtonIntegrator::cundallDamp2nd: an acceleration against the mid-step velocity v + a dt/2.
inline void damp_acceleration(Vec3& a, const Vec3& v, double dt, double lambda) {
  for (int k = 0; k < 3; ++k) a[k] *= 1.0 - lambda * sign_of(a[k] * (v[k] + 0.5 * dt * a[k]));
}

// NewtonIntegrator::cundallDamp1st: a torque against the angular velocity (aspherical bodies).
inline void damp_torque(Vec3& t, const Vec3& omega, double lambda) {
  for (int k = 0; k < 3; ++k) t[k] *= 1.0 - lambda * sign_of(t[k] * omega[k]);
}

}  // namespace ballast::dem
