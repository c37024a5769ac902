#pragma once
// Settling of the loose cloud under gravity (the paper's Sect. 3.3): inter-particle friction lowered
// and non-viscous damping on, in this phase only, until the kinetic energy has decayed.
#include <cstdint>

#include "ballast/dem/simulation.h"
#include "ballast/dem/specimen/phase_progress.h"

namespace ballast::dem {

struct SettleSettings {
  std::uint32_t ballast = 0;  // material whose friction is lowered
  double friction = 0.2;      // during settling (paper)
  double damping = 0.3;       // YADE NewtonIntegrator damping during settling
  // Settled when E_kin <= energy_ratio x M g d (M the moving mass, g gravity, d the clump's longest
  // axis): 1e-4 is a mean speed of about 7 mm/s for the paper's clump, a seventh of the plate speed
  // of the pre-compaction that follows and rearranges the packing anyway.
  double energy_ratio = 1e-4;
  double clump_size = 0;       // m, d above
  double min_time = 0;         // s, not settled before (the cloud's free-fall time: it starts at rest)
  // s, the energy must stay below the threshold this long: a clump at the top of a bounce has no
  // kinetic energy for an instant; 20 ms is the flight time of a bounce 0.5 mm high.
  double hold = 0.02;
  double max_time = 0;         // s, give up after
  std::uint64_t check_every = 100;  // steps between energy checks
};

struct SettleResult {
  bool settled = false;
  double time = 0;              // s, simulated in this phase
  std::uint64_t steps = 0;
  double kinetic_energy = 0;    // J, at the end
  double threshold = 0;         // J, energy_ratio x M g d
};

// Throws std::invalid_argument for settings out of range. Friction and damping are as before on return.
SettleResult settle(Simulation& sim, const SettleSettings& settings, const ProgressFn& progress = {});

}  // namespace ballast::dem
