#pragma once
// Cyclic pre-compaction (the paper's Sect. 3.3): the plate cycles between the upper force and 0 at a
// constant speed until the porosity reaches the target or the cycles run out. The porosity is taken
// each time the plate has just lifted off, from the plate height: the specimen then carries only its
// own weight, as when the experiment's plate was placed and the height recorded.
#include <cstdint>
#include <vector>

#include "ballast/dem/simulation.h"
#include "ballast/dem/specimen/phase_progress.h"
#include "ballast/dem/specimen/specimen_box.h"

namespace ballast::dem {

struct PrecompactSettings {
  double speed = 0.05;         // m/s (paper)
  double upper_force = 3000;   // N (paper)
  double target_porosity = 0.446;
  int max_cycles = 10;
  double solid_volume = 0;     // m3
  // A cycle that lasts longer than this (simulated) means the plate cannot reach the force: an error.
  double max_cycle_time = 2.0;  // s
};

struct PrecompactResult {
  std::vector<double> porosity;  // after each cycle
  double time = 0;               // s, simulated
  std::uint64_t steps = 0;
  bool reached_target = false;
};

// Starts from the plate's current place (put it on the highest sphere first). Throws
// std::invalid_argument for bad settings and std::runtime_error when a cycle does not end.
PrecompactResult precompact(Simulation& sim, const SpecimenBox& box, const PrecompactSettings& settings,
                            const ProgressFn& progress = {});

}  // namespace ballast::dem
