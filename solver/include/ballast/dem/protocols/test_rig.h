#pragma once
// The shear box of Sect. 2 around a prepared specimen, ready for either test.
//
//   lower frame (moves in +x when shearing): floor, four side walls up to the split height, and a
//     lip: a horizontal plate at the split height reaching `lip` metres beyond the -x side, facing up.
//     When the frame has moved by s it closes the gap of width s that opens under the upper
//     frame's -x wall, so that no ballast falls out (the real box's lower frame is long enough).
//   upper frame (fixed): four side walls from the split height up (taller than the box when the
//     specimen stands higher, as loose small specimens do), and a lip at the split height
//     reaching beyond the +x side, facing down, over the lower frame's part that leaves the upper one.
//   plate: a horizontal wall covering the box, facing down, first placed on the highest sphere; it
//     stays level unless the setup gives it a tilt seat.
//
// The specimen's clumps are copied (member spheres in world coordinates, velocities) and take the
// test's ballast material; its walls only tell where the box stands. Contact history is not copied:
// the test's law and material start from the specimen's geometry, as a new YADE scene would.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "ballast/config.h"
#include "ballast/dem/simulation.h"

namespace ballast::dem {

struct RigSetup {
  std::string law;                                       // registered law name
  nlohmann::json law_options = nlohmann::json::object();
  Material ballast;                                      // the test's ballast material
  Material box;                                          // steel
  Box box_size;                                          // the configuration's box (checked against the specimen)
  double lip = 0;                                        // m, at least the shear path
  double density_scale = 1;                              // densities x this, gravity / this
  double time_step_safety = 0.5;                         // of the Rayleigh step
  double gravity = 9.81;                                 // m/s2, before density scaling
  // rad/(N m); 0 keeps the plate level, > 0 sets it on a tilt seat at its centre (control/tilt_seat.h).
  double plate_tilt_compliance = 0;
};

// The study's box, steel, time step and density scaling for a ballast material under a law; the
// lips reach twice the shear path.
RigSetup rig_setup(const Study& study, const Material& ballast, const std::string& law,
                   const nlohmann::json& law_options = nlohmann::json::object());

struct Rig {
  std::uint32_t plate = 0, upper = 0, lower = 0;  // wall groups
  Vec3 origin = Vec3::Zero();                     // m, the floor's corner at (x min, y min)
  double length = 0, width = 0, split_height = 0;  // m
  double plate_start = 0;                         // m, plate height above the floor at the start
  double solid_volume = 0;                        // m3, sum of the spheres (members do not overlap)
  double particle_size = 0;                       // m, longest clump axis (for the inertial number)
  double particle_density = 0;                    // kg/m3, as simulated (after density scaling)

  double plate_area() const { return length * width; }
  // m, plate above floor now.
  double specimen_height(const Simulation& sim) const;
  nlohmann::json to_json() const;
  static Rig from_json(const nlohmann::json& j);
};

struct RiggedTest {
  Simulation sim;
  Rig rig;
};

// Throws std::invalid_argument when the specimen has no axis-aligned box walls, a box of another
// size than box_size, or spheres outside its box.
RiggedTest rig_test(const Simulation& specimen, const RigSetup& setup);

// The largest distance by which a sphere centre lies outside the space the frames and the plate
// enclose (0 when all are inside), with the sphere's index.
struct Escape {
  double distance = 0;  // m
  std::size_t sphere = 0;
};
Escape worst_escape(const Simulation& sim, const Rig& rig);

}  // namespace ballast::dem
