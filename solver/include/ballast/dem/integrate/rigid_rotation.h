#pragma once
// Rotation of asymmetric rigid bodies over one step at constant world angular momentum L, by the
// symmetric splitting of Dullweber, Leimkuhler & McLachlan (J. Chem. Phys. 107, 1997): the free
// body's energy is split into L_k^2/(2 I_k) per principal axis, each part is a rotation about that
// body axis, and the parts are composed as a/2 b/2 c b/2 a/2. Each sub-rotation uses the Cayley
// form (a rotation by 2 atan(phi/2) instead of phi): still exactly orthogonal, so |L| and L in the
// world are kept to rounding, the map stays symplectic and time-reversible, and no sin/cos is needed.
// Energy then has a bounded error of order (omega dt)^2 and no drift.
//
// The five sub-rotations are a long chain of dependent operations, so bodies are rotated a pack at
// a time, one per SIMD lane (lanes.h); one body at a time would leave the CPU waiting on that chain.
// The step is written once over T (a double or a pack) and gives a lane the bits of one body.
#include <cstddef>

#include <Eigen/Core>

#include "ballast/dem/lanes.h"
#include "ballast/dem/model/clumps.h"

namespace ballast::dem {

namespace detail {

// Cayley sub-rotation about body axis k by h L_k / I_k: turns the body-frame L (lk, li, lj) by minus
// that angle and multiplies the unnormalised quaternion by (1, t e_k); (k, i, j) is cyclic.
template <class T>
inline void cayley_about(double h, const T& ik, T& lk, T& li, T& lj, T& qw, T& qk, T& qi, T& qj) {
  const T t = 0.5 * h * lk * ik, t2 = t * t;
  // 1/(1 + t^2) without a division on the chain: the series is exact to rounding below 1e-3.
  const T inv = num::select(t2 < 1e-6, T(1.0 - t2 + t2 * t2), T(1.0 / (1.0 + t2)));
  const T cs = (1.0 - t2) * inv, sn = 2.0 * t * inv, a = li, c = lj;
  li = cs * a + sn * c;
  lj = -sn * a + cs * c;
  const T w = qw, x = qk, y = qi, z = qj;
  qw = w - t * x;
  qk = x + t * w;
  qi = y + t * z;
  qj = z - t * y;
}

// One step of the bodies in the lanes of T. In: q (x y z w, body -> world, unit), world L and
// inverse principal moments. Out: the new q, its rotation matrix (row-major) and world omega.
template <class T>
struct FreeStep {
  T q[4], rotation[9], angular_velocity[3];
};

template <class T>
inline FreeStep<T> free_step(const T (&q)[4], const T (&angular_momentum)[3], const T (&inverse_inertia)[3], double dt) {
  const T &x = q[0], &y = q[1], &z = q[2], &w = q[3];
  const T &a0 = angular_momentum[0], &a1 = angular_momentum[1], &a2 = angular_momentum[2];
  // L in the body frame: R^T L with R written out from the unit quaternion.
  T l0 = (1 - 2 * (y * y + z * z)) * a0 + 2 * (x * y + z * w) * a1 + 2 * (x * z - y * w) * a2;
  T l1 = 2 * (x * y - z * w) * a0 + (1 - 2 * (x * x + z * z)) * a1 + 2 * (y * z + x * w) * a2;
  T l2 = 2 * (x * z + y * w) * a0 + 2 * (y * z - x * w) * a1 + (1 - 2 * (x * x + y * y)) * a2;
  const T &i0 = inverse_inertia[0], &i1 = inverse_inertia[1], &i2 = inverse_inertia[2];
  T qx = x, qy = y, qz = z, qw = w;
  cayley_about(0.5 * dt, i0, l0, l1, l2, qw, qx, qy, qz);
  cayley_about(0.5 * dt, i1, l1, l2, l0, qw, qy, qz, qx);
  cayley_about(dt, i2, l2, l0, l1, qw, qz, qx, qy);
  cayley_about(0.5 * dt, i1, l1, l2, l0, qw, qy, qz, qx);
  cayley_about(0.5 * dt, i0, l0, l1, l2, qw, qx, qy, qz);
  const T s = 1.0 / num::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
  FreeStep<T> out;
  const T nx = qx * s, ny = qy * s, nz = qz * s, nw = qw * s;
  out.q[0] = nx;
  out.q[1] = ny;
  out.q[2] = nz;
  out.q[3] = nw;
  T* r = out.rotation;
  r[0] = 1 - 2 * (ny * ny + nz * nz);
  r[1] = 2 * (nx * ny - nz * nw);
  r[2] = 2 * (nx * nz + ny * nw);
  r[3] = 2 * (nx * ny + nz * nw);
  r[4] = 1 - 2 * (nx * nx + nz * nz);
  r[5] = 2 * (ny * nz - nx * nw);
  r[6] = 2 * (nx * nz - ny * nw);
  r[7] = 2 * (ny * nz + nx * nw);
  r[8] = 1 - 2 * (nx * nx + ny * ny);
  const T o0 = l0 * i0, o1 = l1 * i1, o2 = l2 * i2;
  out.angular_velocity[0] = r[0] * o0 + r[1] * o1 + r[2] * o2;
  out.angular_velocity[1] = r[3] * o0 + r[4] * o1 + r[5] * o2;
  out.angular_velocity[2] = r[6] * o0 + r[7] * o1 + r[8] * o2;
  return out;
}

}  // namespace detail

// Turns the bodies c0, c0 + 1, ... of c, one per lane of T (a double: body c0 alone), over dt at
// their angular momentum: writes their orientation and angular velocity and returns the step,
// whose rotation matrices the members' placement then takes from the lanes.
// flatten: GCC otherwise leaves the sub-rotations and the pack operations as calls.
template <class T>
[[gnu::flatten]] inline detail::FreeStep<T> free_rotation(Clumps& c, std::size_t c0, double dt) {
  T q[4], l[3], i[3];
  for (std::size_t k = 0; k < 4; ++k) q[k] = from_lanes<T>([&](std::size_t b) { return c.orientation[c0 + b].coeffs()[k]; });
  for (std::size_t k = 0; k < 3; ++k) {
    l[k] = from_lanes<T>([&](std::size_t b) { return c.angular_momentum[c0 + b][k]; });
    i[k] = from_lanes<T>([&](std::size_t b) { return c.inverse_inertia[c0 + b][k]; });
  }
  const detail::FreeStep<T> out = detail::free_step(q, l, i, dt);
  for (std::size_t b = 0; b < lane_count<T>; ++b) {
    for (std::size_t k = 0; k < 4; ++k) c.orientation[c0 + b].coeffs()[k] = lane_of(out.q[k], b);
    for (std::size_t k = 0; k < 3; ++k) c.angular_velocity[c0 + b][k] = lane_of(out.angular_velocity[k], b);
  }
  return out;
}

struct Rotated {
  Eigen::Matrix3d rotation;  // body -> world at the new orientation
  Vec3 angular_velocity;     // rad/s, world frame, at the new orientation
};

// One body, Eigen types.
inline Rotated free_rotation(Quat& q, const Vec3& angular_momentum, const Vec3& inverse_inertia, double dt) {
  const double q_in[4] = {q.x(), q.y(), q.z(), q.w()};
  const double l[3] = {angular_momentum.x(), angular_momentum.y(), angular_momentum.z()};
  const double i[3] = {inverse_inertia.x(), inverse_inertia.y(), inverse_inertia.z()};
  const detail::FreeStep<double> out = detail::free_step(q_in, l, i, dt);
  q.coeffs() = Eigen::Vector4d(out.q[0], out.q[1], out.q[2], out.q[3]);
  Rotated r;
  r.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(out.rotation);
  r.angular_velocity = Vec3(out.angular_velocity[0], out.angular_velocity[1], out.angular_velocity[2]);
  return r;
}

// Advances q by a prescribed world angular velocity (a non-dynamic body).
inline void kinematic_rotation(Quat& q, const Vec3& omega, double dt) {
  const Vec3 half = 0.5 * dt * omega;
  Quat step(1.0, half.x(), half.y(), half.z());
  q = step * q;
  q.normalize();
}

}  // namespace ballast::dem
