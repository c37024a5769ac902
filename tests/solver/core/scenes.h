#pragma once
// Small scenes shared by the core tests.
#include <array>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <cstdint>
#include <random>

#include "ballast/dem/simulation.h"
#include "test_materials.h"

namespace ballast::dem::testing {

// The paper's clump (config/paper.json) in its template frame.
inline std::array<Vec3, 3> paper_clump_centres() {
  return {Vec3(0, 0, 0), Vec3(12.8e-3, 0, 0), Vec3(7.46875e-3, 9.392433e-3, 0)};
}
inline constexpr std::array<double, 3> paper_clump_radii{7e-3, 5.8e-3, 5e-3};

// An open steel box (floor and four sides) of side `side`, groups "floor" and "sides".
inline void add_box(Simulation& sim, double side, std::uint32_t steel) {
  const auto floor = sim.add_wall_group("floor");
  const auto sides = sim.add_wall_group("sides");
  const double h = 0.5 * side;
  sim.add_wall(Wall{.centre = Vec3(h, h, 0), .normal = Vec3::UnitZ(), .u = Vec3::UnitX(), .v = Vec3::UnitY(),
                    .half_u = h, .half_v = h, .material = steel, .group = floor});
  for (int a = 0; a < 2; ++a)
    for (int s = 0; s < 2; ++s) {
      Vec3 n = Vec3::Zero(), c(h, h, side);
      n[a] = s == 0 ? 1.0 : -1.0;
      c[a] = s == 0 ? 0.0 : side;
      const Vec3 u = a == 0 ? Vec3::UnitY() : Vec3::UnitX();
      sim.add_wall(Wall{.centre = c, .normal = n, .u = u, .v = Vec3::UnitZ(), .half_u = h, .half_v = side,
                        .material = steel, .group = sides});
    }
}

// Paper clumps on a lattice in a box of per_side lattice cells (0.4 mm between the spheres that bound
// them about their centres of mass, radius 13.63 mm), turned at random (fixed seed), falling under
// 100 g with numerical damping 0.5: within a few thousand steps they pile up on the floor.
inline Simulation lattice_drop(int per_side, int layers, double skin) {
  Simulation sim("hertz_mindlin");
  const auto calcite_id = sim.add_material(calcite());
  const auto steel_id = sim.add_material(steel());
  const double spacing = 2 * 13.63e-3 + 0.4e-3;
  add_box(sim, per_side * spacing, steel_id);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto centres = paper_clump_centres();
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < per_side; ++j)
      for (int i = 0; i < per_side; ++i) {
        const Vec3 at((i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing);
        const Quat q = Quat(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized());
        std::array<Vec3, 3> world;
        // The template's centre of mass is at (5.174, 1.771, 0) mm (volumes 343 : 195.1 : 125).
        for (int m = 0; m < 3; ++m) world[m] = at + q * (centres[m] - Vec3(5.174e-3, 1.771e-3, 0));
        sim.add_clump(world, paper_clump_radii, calcite_id);
      }
  sim.set_skin(skin);
  sim.set_time_step(2e-6);
  sim.set_gravity(Vec3(0, 0, -100 * 9.81));
  sim.set_numerical_damping(0.5);
  return sim;
}

// 144 clumps (6 x 6 x 4) after 10000 steps of lattice_drop: a pile, still settling and shaking
// under 100 g, with 150-250 contacts that keep forming and breaking, so that every path of the
// engine runs. Built once per test program and kept as a snapshot.
inline Simulation shaking_pile(double skin) {
  struct Cache {
    std::filesystem::path file;
    Cache() : file(std::filesystem::temp_directory_path() / ("ballast_pile_" + std::to_string(::getpid()) + ".h5")) {
      Simulation sim = lattice_drop(6, 4, 1e-3);
      sim.run(10000);
      sim.save_snapshot(file);
    }
    ~Cache() { std::filesystem::remove(file); }
  };
  static const Cache cache;
  Simulation sim = Simulation::load_snapshot(cache.file);
  sim.set_skin(skin);
  return sim;
}

}  // namespace ballast::dem::testing
