#include "packing.h"

#include <cstdio>

#include "ballast/dem/geometry/loose_cloud.h"

namespace ballast::dem::bench {

Simulation packing(const Study& study, const PackingRecipe& recipe, const std::filesystem::path& path) {
  if (std::filesystem::exists(path)) return Simulation::load_snapshot(path);
  std::fprintf(stderr, "dem-bench: making the packing %s (once)\n", path.c_str());
  const ClumpTemplate clump = build_clump_template(study.clump);
  const Box& box = study.specimen.box;
  Simulation sim("hertz_mindlin");
  const auto ballast = sim.add_material(study.material(recipe.material));
  const auto steel = sim.add_material(study.material(study.box_material));
  CloudRegion region;
  region.x_max = box.length;
  region.y_max = box.width;
  const auto poses = loose_cloud(clump, recipe.clumps, region, 20180901);
  double top = box.height;
  for (const auto& p : poses) top = std::max(top, p.position.z() + clump.enclosing_radius);
  // Floor and four sides tall enough for the cloud.
  const auto group = sim.add_wall_group("box");
  const double hx = 0.5 * box.length, hy = 0.5 * box.width, hz = 0.5 * top;
  sim.add_wall(Wall{.centre = Vec3(hx, hy, 0), .normal = Vec3::UnitZ(), .u = Vec3::UnitX(), .v = Vec3::UnitY(),
                    .half_u = hx, .half_v = hy, .material = steel, .group = group});
  sim.add_wall(Wall{.centre = Vec3(0, hy, hz), .normal = Vec3::UnitX(), .u = Vec3::UnitY(), .v = Vec3::UnitZ(),
                    .half_u = hy, .half_v = hz, .material = steel, .group = group});
  sim.add_wall(Wall{.centre = Vec3(box.length, hy, hz), .normal = -Vec3::UnitX(), .u = Vec3::UnitY(),
                    .v = -Vec3::UnitZ(), .half_u = hy, .half_v = hz, .material = steel, .group = group});
  sim.add_wall(Wall{.centre = Vec3(hx, 0, hz), .normal = Vec3::UnitY(), .u = Vec3::UnitZ(), .v = Vec3::UnitX(),
                    .half_u = hz, .half_v = hx, .material = steel, .group = group});
  sim.add_wall(Wall{.centre = Vec3(hx, box.width, hz), .normal = -Vec3::UnitY(), .u = Vec3::UnitZ(),
                    .v = -Vec3::UnitX(), .half_u = hz, .half_v = hx, .material = steel, .group = group});
  for (const auto& p : poses) sim.add_clump(sphere_centres(clump, p), clump.radii, ballast);
  sim.set_skin(recipe.skin);
  sim.set_time_step(recipe.time_step);
  // Dropped under 100 g (a tenth of the fall time of 1 g), then relaxed under 10 g and 1 g, with
  // YADE-style damping throughout: a dense, partly settled packing, not a finished specimen.
  const struct {
    double g;
    int steps;
  } phases[] = {{100, 60000}, {10, 15000}, {1, 15000}};
  for (const auto& ph : phases) {
    sim.set_gravity(Vec3(0, 0, -9.81 * ph.g));
    sim.set_numerical_damping(0.5);
    for (int k = 0; k < ph.steps; k += 5000) {
      sim.run(5000);
      std::fprintf(stderr, "  %g g, t = %.4f s, kinetic energy %.3g J, %zu contacts\n", ph.g, sim.time(),
                   sim.kinetic_energy(), sim.contact_statistics().contacts);
    }
  }
  sim.save_snapshot(path);
  return sim;
}

}  // namespace ballast::dem::bench
