#pragma once
// Rotation of an asymmetric rigid body over one step at constant world angular momentum L, by the
// symmetric splitting of Dullweber, Leimkuhler & McLachlan (J. Chem. Phys. 107, 1997): the free
// body's energy is split into L_k^2/(2 I_k) per principal axis, each part is a rotation about that
// body axis, and the parts are composed as a/2 b/2 c b/2 a/2. Each sub-rotation uses the Cayley
// form (a rotation by 2 atan(phi/2) instead of phi): still exactly orthogonal, so |L| and L in the
// world are kept to rounding, the map stays symplectic and time-reversible, and no sin/cos is needed.
// Energy then has a bounded error of order (omega dt)^2 and no drift.
#include "ballast/dem/model/clumps.h"

namespace ballast::dem {

// Advances q (body -> world) by dt for world angular momentum L and principal moments I.
// Returns the world angular velocity at the new orientation.
inline Vec3 free_rotation(Quat& q, const Vec3& angular_momentum, const Vec3& inertia, double dt) {
  Vec3 lb = q.toRotationMatrix().transpose() * angular_momentum;  // body frame
  Eigen::Vector4d c = q.coeffs();  // x, y, z, w
  const auto about = [&](int k, double h) {
    const double t = 0.5 * h * lb[k] / inertia[k];
    const double inv = 1.0 / (1.0 + t * t);
    const double cs = (1.0 - t * t) * inv, sn = 2.0 * t * inv;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    // The body turns by +phi about axis k, so the fixed L turns by -phi in body coordinates.
    const double li = lb[i], lj = lb[j];
    lb[i] = cs * li + sn * lj;
    lb[j] = -sn * li + cs * lj;
    // q <- q (1, t e_k), normalised once at the end.
    const double w = c[3];
    Eigen::Vector4d r;
    r[3] = w - t * c[k];
    r[k] = c[k] + t * w;
    r[i] = c[i] + t * c[j];
    r[j] = c[j] - t * c[i];
    c = r;
  };
  about(0, 0.5 * dt);
  about(1, 0.5 * dt);
  about(2, dt);
  about(1, 0.5 * dt);
  about(0, 0.5 * dt);
  q.coeffs() = c / c.norm();
  return q.toRotationMatrix() * lb.cwiseQuotient(inertia);
}

// Advances q by a prescribed world angular velocity (a non-dynamic body).
inline void kinematic_rotation(Quat& q, const Vec3& omega, double dt) {
  const Vec3 half = 0.5 * dt * omega;
  Quat step(1.0, half.x(), half.y(), half.z());
  q = step * q;
  q.normalize();
}

}  // namespace ballast::dem
