#pragma once
// Rotation of asymmetric rigid bodies over one step at constant world angular momentum L, by the
// symmetric splitting of Dullweber, Leimkuhler & McLachlan (J. Chem. Phys. 107, 1997): the free
// body's energy is split into L_k^2/(2 I_k) per principal axis, each part is a rotation about that
// body axis, and the parts are composed as a/2 b/2 c b/2 a/2. Each sub-rotation uses the Cayley
// form (a rotation by 2 atan(phi/2) instead of phi): still exactly orthogonal, so |L| and L in the
// world are kept to rounding, the map stays symplectic and time-reversible, and no sin/cos is needed.
// Energy then has a bounded error of order (omega dt)^2 and no drift.
//
// The five sub-rotations are a long chain of dependent operations, so bodies are rotated N at a
// time on raw arrays whose lanes the compiler vectorises; one body at a time would leave the CPU
// waiting on that chain.
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "ballast/dem/model/clumps.h"

namespace ballast::dem {

inline constexpr std::size_t rotation_batch = 8;

namespace detail {

// Cayley sub-rotation about body axis k by h L_k / I_k: turns the body-frame L (lk, li, lj) by minus
// that angle and multiplies the unnormalised quaternion by (1, t e_k); (k, i, j) is cyclic.
template <std::size_t N>
inline void cayley_about(double h, const double* ik, double* lk, double* li, double* lj, double* qw, double* qk,
                         double* qi, double* qj) {
#pragma omp simd
  for (std::size_t b = 0; b < N; ++b) {
    const double t = 0.5 * h * lk[b] * ik[b], t2 = t * t;
    // 1/(1 + t^2) without a division on the chain: the series is exact to rounding below 1e-3.
    const double inv = t2 < 1e-6 ? 1.0 - t2 + t2 * t2 : 1.0 / (1.0 + t2);
    const double cs = (1.0 - t2) * inv, sn = 2.0 * t * inv, a = li[b], c = lj[b];
    li[b] = cs * a + sn * c;
    lj[b] = -sn * a + cs * c;
    const double w = qw[b], x = qk[b], y = qi[b], z = qj[b];
    qw[b] = w - t * x;
    qk[b] = x + t * w;
    qi[b] = y + t * z;
    qj[b] = z - t * y;
  }
}

}  // namespace detail

// N bodies: q holds 4 doubles per body (x y z w, body -> world, unit; Eigen's layout), angular
// momentum and inverse principal moments 3 each. Writes the new q, each new rotation matrix
// (9 doubles, row-major) and the new world angular velocity (3 doubles).
template <std::size_t N>
inline void free_rotation(double* __restrict q, const double* __restrict angular_momentum,
                          const double* __restrict inverse_inertia, double dt, double* __restrict rotation,
                          double* __restrict angular_velocity) {
  double qx[N], qy[N], qz[N], qw[N], l0[N], l1[N], l2[N], i0[N], i1[N], i2[N];
#pragma omp simd
  for (std::size_t b = 0; b < N; ++b) {
    const double x = q[4 * b], y = q[4 * b + 1], z = q[4 * b + 2], w = q[4 * b + 3];
    const double a0 = angular_momentum[3 * b], a1 = angular_momentum[3 * b + 1], a2 = angular_momentum[3 * b + 2];
    qx[b] = x;
    qy[b] = y;
    qz[b] = z;
    qw[b] = w;
    // L in the body frame: R^T L with R written out from the unit quaternion.
    l0[b] = (1 - 2 * (y * y + z * z)) * a0 + 2 * (x * y + z * w) * a1 + 2 * (x * z - y * w) * a2;
    l1[b] = 2 * (x * y - z * w) * a0 + (1 - 2 * (x * x + z * z)) * a1 + 2 * (y * z + x * w) * a2;
    l2[b] = 2 * (x * z + y * w) * a0 + 2 * (y * z - x * w) * a1 + (1 - 2 * (x * x + y * y)) * a2;
    i0[b] = inverse_inertia[3 * b];
    i1[b] = inverse_inertia[3 * b + 1];
    i2[b] = inverse_inertia[3 * b + 2];
  }
  detail::cayley_about<N>(0.5 * dt, i0, l0, l1, l2, qw, qx, qy, qz);
  detail::cayley_about<N>(0.5 * dt, i1, l1, l2, l0, qw, qy, qz, qx);
  detail::cayley_about<N>(dt, i2, l2, l0, l1, qw, qz, qx, qy);
  detail::cayley_about<N>(0.5 * dt, i1, l1, l2, l0, qw, qy, qz, qx);
  detail::cayley_about<N>(0.5 * dt, i0, l0, l1, l2, qw, qx, qy, qz);
#pragma omp simd
  for (std::size_t b = 0; b < N; ++b) {
    const double s = 1.0 / std::sqrt(qx[b] * qx[b] + qy[b] * qy[b] + qz[b] * qz[b] + qw[b] * qw[b]);
    const double x = qx[b] * s, y = qy[b] * s, z = qz[b] * s, w = qw[b] * s;
    q[4 * b] = x;
    q[4 * b + 1] = y;
    q[4 * b + 2] = z;
    q[4 * b + 3] = w;
    double* r = rotation + 9 * b;
    r[0] = 1 - 2 * (y * y + z * z);
    r[1] = 2 * (x * y - z * w);
    r[2] = 2 * (x * z + y * w);
    r[3] = 2 * (x * y + z * w);
    r[4] = 1 - 2 * (x * x + z * z);
    r[5] = 2 * (y * z - x * w);
    r[6] = 2 * (x * z - y * w);
    r[7] = 2 * (y * z + x * w);
    r[8] = 1 - 2 * (x * x + y * y);
    const double o0 = l0[b] * i0[b], o1 = l1[b] * i1[b], o2 = l2[b] * i2[b];
    angular_velocity[3 * b] = r[0] * o0 + r[1] * o1 + r[2] * o2;
    angular_velocity[3 * b + 1] = r[3] * o0 + r[4] * o1 + r[5] * o2;
    angular_velocity[3 * b + 2] = r[6] * o0 + r[7] * o1 + r[8] * o2;
  }
}

struct Rotated {
  Eigen::Matrix3d rotation;  // body -> world at the new orientation
  Vec3 angular_velocity;     // rad/s, world frame, at the new orientation
};

// One body, Eigen types.
inline Rotated free_rotation(Quat& q, const Vec3& angular_momentum, const Vec3& inverse_inertia, double dt) {
  double rot[9];
  Rotated out;
  free_rotation<1>(q.coeffs().data(), angular_momentum.data(), inverse_inertia.data(), dt, rot,
                   out.angular_velocity.data());
  out.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rot);
  return out;
}

// Advances q by a prescribed world angular velocity (a non-dynamic body).
inline void kinematic_rotation(Quat& q, const Vec3& omega, double dt) {
  const Vec3 half = 0.5 * dt * omega;
  Quat step(1.0, half.x(), half.y(), half.z());
  q = step * q;
  q.normalize();
}

}  // namespace ballast::dem
