// clump-order-bench: how the order of the clumps changes the engine's speed. Threads split the
// clumps and the contact rows by index, so the order decides which thread holds which part of the
// box. The program takes dem-bench's packing and adds its clumps again to two engines: one in order
// of height (the layer order a loose cloud used to have), one in order of x (loose_cloud.h). Both
// start from the same positions and velocities without contact history, so the physics is the
// same. It times them in turn and prints each round's ratio and their median.
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>

#include "ballast/analysis/statistics.h"
#include "ballast/dem/simulation.h"
#include "engine_timing.h"

namespace {

using namespace ballast::dem;

// The clumps of `from` in the order `order`, with their materials, walls, velocities and settings.
Simulation in_order(const Simulation& from, const std::vector<std::uint32_t>& order) {
  Simulation to(from.law());
  for (const ballast::Material& m : from.materials()) to.add_material(m);
  for (const WallGroup& g : from.wall_groups()) to.add_wall_group(g.name);
  for (const Wall& w : from.walls()) to.add_wall(w);
  const Spheres& s = from.spheres();
  const Clumps& c = from.clumps();
  for (const std::uint32_t k : order) {
    const std::uint32_t first = c.first_sphere[k], count = c.sphere_count[k];
    const std::vector<Vec3> centres(s.position.begin() + first, s.position.begin() + first + count);
    const std::vector<double> radii(s.radius.begin() + first, s.radius.begin() + first + count);
    const std::uint32_t id = to.add_clump(centres, radii, s.material[first]);
    to.set_velocity(id, c.velocity[k]);
    to.set_angular_velocity(id, c.angular_velocity[k]);
  }
  to.set_skin(from.skin());
  to.set_time_step(from.time_step());
  to.set_gravity(from.gravity());
  to.set_numerical_damping(0.0);
  return to;
}

std::vector<std::uint32_t> by_axis(const Clumps& c, int axis) {
  std::vector<std::uint32_t> order(c.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return c.position[a][axis] < c.position[b][axis]; });
  return order;
}

double rate(Simulation& sim, std::uint64_t steps) {
  const bench::Timing t = bench::timed([&] { sim.run(steps); });
  return static_cast<double>(steps) * static_cast<double>(sim.spheres().size()) / t.wall;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Speed of the DEM engine with the same clumps in layer order and in order of x."};
  std::filesystem::path packing = "build/dem-bench/packing-x.h5";
  std::uint64_t steps = 1500, warmup = 300;
  int threads = 2, rounds = 5;
  app.add_option("--packing", packing, "a snapshot of clumps, as dem-bench writes (run dem-bench first)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  app.add_option("--threads", threads, "threads of both engines")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--steps", steps, "timed steps per round and engine")->capture_default_str();
  app.add_option("--warmup", warmup, "untimed steps first, in which the contacts form")->capture_default_str();
  app.add_option("--rounds", rounds, "rounds, each timing both engines in turn")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    omp_set_num_threads(threads);
    const Simulation from = Simulation::load_snapshot(packing);
    Simulation layers = in_order(from, by_axis(from.clumps(), 2)), slabs = in_order(from, by_axis(from.clumps(), 0));
    layers.run(warmup);
    slabs.run(warmup);
    std::printf("%zu clumps, %zu spheres, %d threads, %llu steps a round\n%6s %14s %14s %8s\n", from.clumps().size(),
                from.spheres().size(), threads, static_cast<unsigned long long>(steps), "round", "layers [st/s]",
                "x order [st/s]", "ratio");
    std::vector<double> ratios;
    for (int r = 1; r <= rounds; ++r) {
      const double a = rate(layers, steps), b = rate(slabs, steps);
      ratios.push_back(b / a);
      std::printf("%6d %14.3e %14.3e %8.3f\n", r, a, b, b / a);
    }
    std::printf("x order / layer order on %d threads: %.3f times (median of %d rounds)\n", threads,
                ballast::analysis::median(ratios), rounds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clump-order-bench: %s\n", e.what());
    return 1;
  }
}
