#pragma once
// The box a specimen is made in, as walls of the engine: group "box" holds the floor (z = 0, facing
// up) and four side walls (x = 0, x = length, y = 0, y = width, facing in); group "plate" holds the
// loading plate (facing down). All are unbounded planes, so a loose specimen standing taller than the
// box cannot spill. The test rig (protocols/test_rig.h) reads the box's place and size from them.
#include <cstdint>

#include "ballast/dem/simulation.h"

namespace ballast::dem {

struct SpecimenBox {
  double length = 0, width = 0;  // m, inner x and y sizes; the floor's corner is the origin
  std::uint32_t box_group = 0, plate_group = 0;

  double plate_height(const Simulation& sim) const;  // m above the floor
  // Moves the plate (a jump, not a motion) so that its face is at `height` above the floor.
  void place_plate(Simulation& sim, double height) const;
  // N, the force the specimen pushes the plate up with.
  double plate_force(const Simulation& sim) const;
};

// Adds the walls, the plate first at plate_height, all of `material`.
SpecimenBox add_specimen_box(Simulation& sim, double length, double width, double plate_height,
                             std::uint32_t material);

// m, the top of the highest sphere above the floor (0 without spheres).
double highest_sphere_top(const Simulation& sim);

}  // namespace ballast::dem
