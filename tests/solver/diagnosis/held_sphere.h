#pragma once
// A calcite sphere (config/paper.json's CDM set: E 60 GPa, sigma_max 600 MPa, beta 0.0154) held
// (not dynamic) 20 um into a steel floor, where its contact yields: the scene of the creep and
// abrasion tests. Its one contact is wall pair 0; the floor is wall group 0.
#include <string>

#include "ballast/dem/simulation.h"

namespace ballast::dem::testing {

struct HeldSphere {
  Simulation sim;
  std::uint32_t sphere = 0, floor = 0;
};

inline HeldSphere held_sphere_on_floor(const std::string& law, const nlohmann::json& options) {
  HeldSphere h{Simulation(law, options)};
  Material rock{"calcite", 60e9, 0.2, 0.45, 2822.2, 600e6, 0.0154, 0, 0};
  Material steel{"steel", 200e9, 0.28, 0.2, 7833.34, std::nullopt, std::nullopt, 0, 0};
  const auto rock_id = h.sim.add_material(rock), steel_id = h.sim.add_material(steel);
  Wall floor;
  floor.material = steel_id;
  floor.group = h.floor = h.sim.add_wall_group("floor");
  h.sim.add_wall(floor);
  BodyMotion held;
  held.dynamic = false;
  const double radius = 5e-3;
  h.sphere = h.sim.add_sphere(Vec3(0, 0, radius - 20e-6), radius, rock_id, held);
  h.sim.set_time_step(0.5 * h.sim.stable_time_step().limit);
  return h;
}

}  // namespace ballast::dem::testing
