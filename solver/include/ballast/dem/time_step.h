#pragma once
// Critical time-step estimates for spheres (shared/research/dem-engines.md 2.3, contact-laws.md 1.7).
#include <string>

#include "ballast/config.h"

namespace ballast::dem {

// Rayleigh-wave step pi r sqrt(rho/G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)).
double rayleigh_time_step(double radius, const Material& m);
// YADE's PWaveTimeStep for one sphere: r / sqrt(E/rho).
double p_wave_time_step(double radius, const Material& m);

struct StableStep {
  double limit = 0;       // s; infinite without spheres
  std::size_t sphere = 0; // the sphere that sets it
  std::string why;        // for messages, e.g. "Rayleigh step of sphere 12 (r = 5 mm, calcite)"
};

}  // namespace ballast::dem
