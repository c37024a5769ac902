// A torque-free asymmetric clump: the integrator must keep the angular momentum and the energy and
// follow Euler's equations (not the spherical-body shortcut omega = L / I).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "ballast/dem/integrate/rigid_rotation.h"
#include "ballast/dem/simulation.h"
#include "test_materials.h"

namespace ballast::dem {
namespace {

// Euler's equations in the body frame, dL/dt = L x (I^-1 L), by classical RK4: the reference.
Vec3 euler_rk4(Vec3 l, const Vec3& inertia, double dt, int steps) {
  const auto f = [&](const Vec3& x) -> Vec3 { return x.cross(x.cwiseQuotient(inertia)); };
  for (int k = 0; k < steps; ++k) {
    const Vec3 k1 = f(l), k2 = f(l + 0.5 * dt * k1), k3 = f(l + 0.5 * dt * k2), k4 = f(l + dt * k3);
    l += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return l;
}

TEST(SolverFreeRotation, AsymmetricClumpKeepsMomentumAndEnergyOver1e5Steps) {
  Simulation sim("hertz_mindlin");
  const auto calcite = sim.add_material(testing::calcite());
  // The paper's clump (config/paper.json): three spheres of 7, 5.8 and 5 mm, a planar triangle.
  const Vec3 centres[] = {Vec3(0, 0, 0), Vec3(12.8e-3, 0, 0), Vec3(7.46875e-3, 9.392433e-3, 0)};
  const double radii[] = {7e-3, 5.8e-3, 5e-3};
  const auto id = sim.add_clump(centres, radii, calcite);
  // Spinning near the intermediate axis would be chaotic; this start tumbles strongly but regularly.
  sim.set_angular_velocity(id, Vec3(40.0, 120.0, -70.0));
  sim.set_time_step(2e-6);  // s: a DEM-sized step (the Rayleigh step of the 5 mm sphere is 5.8 us)

  const Clumps& c = sim.clumps();
  const Vec3 l0 = c.angular_momentum[id];
  const Vec3 inertia = c.principal_inertia[id];
  const Vec3 lb0 = c.orientation[id].toRotationMatrix().transpose() * l0;
  const double e0 = sim.kinetic_energy();
  const Vec3 w0 = c.angular_velocity[id];
  double worst_energy = 0;
  const int steps = 100000;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    if (k % 100 == 0) worst_energy = std::max(worst_energy, std::abs(sim.kinetic_energy() - e0) / e0);
  }
  // Acceptance of issue 5: angular momentum to 1e-9 relative, energy to 1e-6, over 1e5 steps.
  EXPECT_LT((c.angular_momentum[id] - l0).norm() / l0.norm(), 1e-9);
  // The world angular momentum recomputed from the state (R I R^T omega) must agree as well.
  const Eigen::Matrix3d rot = c.orientation[id].toRotationMatrix();
  const Vec3 l_from_omega = rot * inertia.cwiseProduct(rot.transpose() * c.angular_velocity[id]);
  EXPECT_LT((l_from_omega - l0).norm() / l0.norm(), 1e-9);
  EXPECT_LT(worst_energy, 1e-6);
  // The body really tumbles: omega has changed direction, unlike under the spherical shortcut.
  EXPECT_LT(c.angular_velocity[id].normalized().dot(w0.normalized()), 0.99);
  // And it tumbles as Euler's equations say: body-frame L against an RK4 solution with dt/4.
  const Vec3 lb = rot.transpose() * c.angular_momentum[id];
  const Vec3 lb_ref = euler_rk4(lb0, inertia, 0.5e-6, 4 * steps);
  EXPECT_LT((lb - lb_ref).norm() / l0.norm(), 1e-4) << "lb " << lb.transpose() << " ref " << lb_ref.transpose();
  // Translation untouched.
  EXPECT_EQ(c.velocity[id], Vec3::Zero());
}

TEST(SolverFreeRotation, SphereSpinsAtLOverI) {
  Quat q = Quat::Identity();
  const Vec3 l(0.0, 0.0, 2.0), inverse_inertia(2.0, 2.0, 2.0);
  Vec3 w;
  for (int k = 0; k < 1000; ++k) w = free_rotation(q, l, inverse_inertia, 1e-3).angular_velocity;
  EXPECT_NEAR(w.z(), 4.0, 1e-12);
  // 1000 steps of 4 rad/s x 1 ms about z; the Cayley step turns by 2 atan(omega dt / 2) each.
  const double per_step = 2.0 * std::atan(0.5 * 4.0 * 1e-3);
  EXPECT_NEAR(2.0 * std::atan2(q.z(), q.w()), 1000 * per_step, 1e-9);
  EXPECT_NEAR(1000 * per_step, 4.0, 1e-5);
}

// The integrator turns a pack of bodies at a time: each lane must give the bits of that body turned
// alone, including lanes that take the exact 1/(1 + t^2) instead of its series (fast spins).
TEST(SolverFreeRotation, APackOfBodiesTurnsAsEachBodyAlone) {
  Clumps packed;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n = 2 * pack_width;
  for (std::size_t b = 0; b < n; ++b) {
    packed.orientation.push_back(Quat(unit(random), unit(random), unit(random), unit(random)).normalized());
    // Lanes alternate between spins of a few rad/s and of 1e4 rad/s (t^2 above 1e-6 at this step).
    const double scale = b % 2 ? 1e4 : 3.0;
    packed.angular_momentum.push_back(scale * 1e-5 * Vec3(unit(random), unit(random), unit(random)));
    packed.inverse_inertia.push_back(1e5 * Vec3(1.0 + 0.5 * unit(random), 1.5, 2.0 + 0.5 * unit(random)));
    packed.angular_velocity.push_back(Vec3::Zero());
  }
  Clumps alone = packed;
  const double dt = 2e-6;
  for (std::size_t c0 = 0; c0 < n; c0 += pack_width) {
    const detail::FreeStep<Pack> turned = free_rotation<Pack>(packed, c0, dt);
    for (std::size_t b = c0; b < c0 + pack_width; ++b) {
      const detail::FreeStep<double> one = free_rotation<double>(alone, b, dt);
      for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(turned.rotation[k][b - c0], one.rotation[k]) << "body " << b;
      EXPECT_EQ(packed.orientation[b].coeffs(), alone.orientation[b].coeffs()) << "body " << b;
      EXPECT_EQ(packed.angular_velocity[b], alone.angular_velocity[b]) << "body " << b;
    }
  }
}

}  // namespace
}  // namespace ballast::dem
