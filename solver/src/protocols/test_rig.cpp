#include "ballast/dem/protocols/test_rig.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace ballast::dem {

namespace {

struct BoxPlanes {
  std::optional<double> x_min, x_max, y_min, y_max, floor;
};

// Where the specimen's box stands, from its inward-facing axis-aligned walls.
BoxPlanes find_box(const Simulation& sim) {
  BoxPlanes b;
  auto keep = [](std::optional<double>& slot, double value) { if (!slot) slot = value; };
  for (const Wall& w : sim.walls()) {
    const Vec3 c = current_centre(w, sim.wall_group(w.group));
    const Vec3& n = w.normal;
    if (n.x() > 1 - 1e-9) keep(b.x_min, c.x());
    else if (n.x() < -1 + 1e-9) keep(b.x_max, c.x());
    else if (n.y() > 1 - 1e-9) keep(b.y_min, c.y());
    else if (n.y() < -1 + 1e-9) keep(b.y_max, c.y());
    else if (n.z() > 1 - 1e-9) keep(b.floor, c.z());
  }
  if (!b.x_min || !b.x_max || !b.y_min || !b.y_max || !b.floor)
    throw std::invalid_argument("specimen: no box found (needs inward-facing walls on the four sides and a floor)");
  return b;
}

std::string mm(double metres) {
  std::ostringstream s;
  s << metres * 1e3 << " mm";
  return s.str();
}

// Longest axis of one clump: the largest extent over its member pairs (2 r for a lone sphere).
double longest_axis(const Spheres& s, std::uint32_t first, std::uint32_t count) {
  double longest = 0;
  for (std::uint32_t i = first; i < first + count; ++i)
    for (std::uint32_t j = i; j < first + count; ++j)
      longest = std::max(longest, (s.position[i] - s.position[j]).norm() + s.radius[i] + s.radius[j]);
  return longest;
}

void add_rectangle(Simulation& sim, std::uint32_t group, std::uint32_t material, const Vec3& centre,
                   const Vec3& normal, const Vec3& u, double half_u, const Vec3& v, double half_v) {
  sim.add_wall(Wall{.centre = centre, .normal = normal, .u = u, .v = v, .half_u = half_u, .half_v = half_v,
                    .material = material, .group = group});
}

// Four inward-facing side walls between heights z0 and z1 above the floor corner o.
void add_sides(Simulation& sim, std::uint32_t group, std::uint32_t material, const Vec3& o, double length,
               double width, double z0, double z1) {
  const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY(), Z = Vec3::UnitZ();
  const double zc = 0.5 * (z0 + z1), hz = 0.5 * (z1 - z0);
  add_rectangle(sim, group, material, o + Vec3(0, width / 2, zc), X, Y, width / 2, Z, hz);
  add_rectangle(sim, group, material, o + Vec3(length, width / 2, zc), -X, Y, width / 2, Z, hz);
  add_rectangle(sim, group, material, o + Vec3(length / 2, 0, zc), Y, X, length / 2, Z, hz);
  add_rectangle(sim, group, material, o + Vec3(length / 2, width, zc), -Y, X, length / 2, Z, hz);
}

}  // namespace

RigSetup rig_setup(const Study& study, const Material& ballast, const std::string& law,
                   const nlohmann::json& law_options) {
  RigSetup s;
  s.law = law;
  s.law_options = law_options;
  s.ballast = ballast;
  s.box = study.material(study.box_material);
  s.box_size = study.specimen.box;
  s.lip = 2 * study.shear.path;
  s.density_scale = study.simulation.density_scale;
  s.time_step_safety = study.simulation.time_step_safety;
  return s;
}

double Rig::specimen_height(const Simulation& sim) const {
  return plate_start + sim.wall_group(plate).displacement.z();
}

nlohmann::json Rig::to_json() const {
  return {{"plate", plate}, {"upper", upper}, {"lower", lower},
          {"origin", {origin.x(), origin.y(), origin.z()}}, {"length", length}, {"width", width},
          {"split_height", split_height}, {"plate_start", plate_start}, {"solid_volume", solid_volume},
          {"particle_size", particle_size}, {"particle_density", particle_density}};
}

Rig Rig::from_json(const nlohmann::json& j) {
  Rig r;
  r.plate = j.at("plate").get<std::uint32_t>();
  r.upper = j.at("upper").get<std::uint32_t>();
  r.lower = j.at("lower").get<std::uint32_t>();
  const auto& o = j.at("origin");
  r.origin = Vec3(o.at(0).get<double>(), o.at(1).get<double>(), o.at(2).get<double>());
  r.length = j.at("length").get<double>();
  r.width = j.at("width").get<double>();
  r.split_height = j.at("split_height").get<double>();
  r.plate_start = j.at("plate_start").get<double>();
  r.solid_volume = j.at("solid_volume").get<double>();
  r.particle_size = j.at("particle_size").get<double>();
  r.particle_density = j.at("particle_density").get<double>();
  return r;
}

RiggedTest rig_test(const Simulation& specimen, const RigSetup& setup) {
  if (!(setup.density_scale >= 1)) throw std::invalid_argument("rig: density_scale must be >= 1");
  if (!(setup.lip > 0)) throw std::invalid_argument("rig: the lip must be longer than 0");
  const BoxPlanes planes = find_box(specimen);
  Rig rig;
  rig.origin = Vec3(*planes.x_min, *planes.y_min, *planes.floor);
  rig.length = *planes.x_max - *planes.x_min;
  rig.width = *planes.y_max - *planes.y_min;
  rig.split_height = setup.box_size.split_height;
  const double tolerance = 1e-6;
  if (std::abs(rig.length - setup.box_size.length) > tolerance || std::abs(rig.width - setup.box_size.width) > tolerance)
    throw std::invalid_argument("specimen: its box is " + mm(rig.length) + " x " + mm(rig.width) +
                                " but the configuration's is " + mm(setup.box_size.length) + " x " +
                                mm(setup.box_size.width));

  const Spheres& s = specimen.spheres();
  const Clumps& c = specimen.clumps();
  if (c.size() == 0) throw std::invalid_argument("specimen: no clumps");
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec3 rel = s.position[k] - rig.origin;
    if (rel.x() < 0 || rel.x() > rig.length || rel.y() < 0 || rel.y() > rig.width || rel.z() < 0)
      throw std::invalid_argument("specimen: sphere " + std::to_string(k) + " lies outside its box");
    top = std::max(top, rel.z() + s.radius[k]);
    rig.solid_volume += 4.0 / 3.0 * std::numbers::pi * std::pow(s.radius[k], 3);
  }
  rig.plate_start = top;

  Simulation sim(setup.law, setup.law_options);
  Material ballast = setup.ballast;
  ballast.density *= setup.density_scale;
  rig.particle_density = ballast.density;
  const std::uint32_t ballast_id = sim.add_material(ballast);
  const std::uint32_t steel = sim.add_material(setup.box);
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::uint32_t first = c.first_sphere[k], count = c.sphere_count[k];
    const std::vector<Vec3> centres(s.position.begin() + first, s.position.begin() + first + count);
    const std::vector<double> radii(s.radius.begin() + first, s.radius.begin() + first + count);
    const std::uint32_t id = sim.add_clump(centres, radii, ballast_id);
    sim.set_velocity(id, c.velocity[k]);
    sim.set_angular_velocity(id, c.angular_velocity[k]);
    rig.particle_size = std::max(rig.particle_size, longest_axis(s, first, count));
  }

  const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY(), Z = Vec3::UnitZ();
  const Vec3& o = rig.origin;
  const double L = rig.length, W = rig.width, split = rig.split_height;
  const double wall_top = std::max(setup.box_size.height, top) + 0.5 * setup.box_size.height;
  rig.lower = sim.add_wall_group("lower_frame");
  add_rectangle(sim, rig.lower, steel, o + Vec3(L / 2, W / 2, 0), Z, X, L / 2, Y, W / 2);
  add_sides(sim, rig.lower, steel, o, L, W, 0, split);
  add_rectangle(sim, rig.lower, steel, o + Vec3(-setup.lip / 2, W / 2, split), Z, X, setup.lip / 2, Y, W / 2);
  rig.upper = sim.add_wall_group("upper_frame");
  add_sides(sim, rig.upper, steel, o, L, W, split, wall_top);
  add_rectangle(sim, rig.upper, steel, o + Vec3(L + setup.lip / 2, W / 2, split), -Z, X, setup.lip / 2, Y, W / 2);
  rig.plate = sim.add_wall_group("plate");
  add_rectangle(sim, rig.plate, steel, o + Vec3(L / 2, W / 2, top), -Z, X, L / 2, Y, W / 2);
  if (setup.plate_tilt_compliance > 0)
    sim.set_tilt_seat(rig.plate, TiltSeat{.pivot = o + Vec3(L / 2, W / 2, top), .axis = -Z,
                                          .compliance = setup.plate_tilt_compliance});

  sim.set_gravity(Vec3(0, 0, -setup.gravity / setup.density_scale));
  sim.set_time_step(setup.time_step_safety * sim.stable_time_step().limit);
  return {std::move(sim), rig};
}

Escape worst_escape(const Simulation& sim, const Rig& rig) {
  const Spheres& s = sim.spheres();
  const double shift = sim.wall_group(rig.lower).displacement.x();
  const double floor = sim.wall_group(rig.lower).displacement.z();
  const double plate = rig.specimen_height(sim);
  Escape worst;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec3 rel = s.position[k] - rig.origin;
    // Below the split the sphere belongs inside the moved lower frame, above it inside the upper.
    const double x0 = rel.z() < rig.split_height ? shift : 0.0;
    const double outside = std::max({x0 - rel.x(), rel.x() - (x0 + rig.length), -rel.y(), rel.y() - rig.width,
                                     floor - rel.z(), rel.z() - plate, 0.0});
    if (outside > worst.distance) worst = {outside, k};
  }
  return worst;
}

}  // namespace ballast::dem
