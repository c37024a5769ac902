#include "ballast/dem/specimen/specimen_box.h"

#include <algorithm>

namespace ballast::dem {
namespace {

Wall plane(const Vec3& centre, const Vec3& normal, const Vec3& u, std::uint32_t material, std::uint32_t group) {
  Wall w;
  w.centre = centre;
  w.normal = normal;
  w.u = u;
  w.v = normal.cross(u);
  w.material = material;
  w.group = group;
  return w;
}

}  // namespace

SpecimenBox add_specimen_box(Simulation& sim, double length, double width, double plate_height,
                             std::uint32_t material) {
  SpecimenBox box;
  box.length = length;
  box.width = width;
  box.box_group = sim.add_wall_group("box");
  box.plate_group = sim.add_wall_group("plate");
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  const Vec3 middle(0.5 * length, 0.5 * width, 0.0);
  sim.add_wall(plane(middle, z, x, material, box.box_group));
  sim.add_wall(plane(Vec3(0, 0.5 * width, 0), x, y, material, box.box_group));
  sim.add_wall(plane(Vec3(length, 0.5 * width, 0), -x, y, material, box.box_group));
  sim.add_wall(plane(Vec3(0.5 * length, 0, 0), y, z, material, box.box_group));
  sim.add_wall(plane(Vec3(0.5 * length, width, 0), -y, z, material, box.box_group));
  sim.add_wall(plane(middle + plate_height * z, -z, x, material, box.plate_group));
  return box;
}

double SpecimenBox::plate_height(const Simulation& sim) const {
  for (const Wall& w : sim.walls())
    if (w.group == plate_group) return current_centre(w, sim.wall_group(plate_group)).z();
  return 0;
}

void SpecimenBox::place_plate(Simulation& sim, double height) const {
  sim.wall_group(plate_group).displacement.z() += height - plate_height(sim);
}

double SpecimenBox::plate_force(const Simulation& sim) const { return sim.wall_group(plate_group).force.z(); }

double highest_sphere_top(const Simulation& sim) {
  const Spheres& s = sim.spheres();
  double top = 0;
  for (std::size_t k = 0; k < s.size(); ++k) top = std::max(top, s.position[k].z() + s.radius[k]);
  return top;
}

}  // namespace ballast::dem
