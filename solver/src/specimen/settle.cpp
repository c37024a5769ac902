#include "ballast/dem/specimen/settle.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ballast::dem {
namespace {

double moving_mass(const Simulation& sim) {
  const Clumps& c = sim.clumps();
  double m = 0;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.dynamic[k]) m += c.mass[k];
  return m;
}

void validate(const SettleSettings& s) {
  if (!(s.friction >= 0) || !(s.damping >= 0 && s.damping < 1) || !(s.energy_ratio > 0) ||
      !(s.clump_size > 0) || !(s.min_time >= 0) || !(s.hold >= 0) || !(s.max_time > s.min_time + s.hold) ||
      s.check_every == 0)
    throw std::invalid_argument(
        "settle: needs friction >= 0, damping in [0, 1), energy ratio > 0, clump size > 0, min time >= 0, "
        "hold >= 0, max time > min time + hold and check_every > 0");
}

// Halfway at the free-fall time, then the decades of energy still to lose.
double estimate_done(double time, double min_time, double energy, double peak, double threshold) {
  if (time < min_time) return 0.5 * time / min_time;
  if (!(peak > threshold) || energy <= threshold) return 1.0;
  const double decades = std::log(peak / std::max(energy, threshold)) / std::log(peak / threshold);
  return 0.5 + 0.5 * std::clamp(decades, 0.0, 1.0);
}

}  // namespace

SettleResult settle(Simulation& sim, const SettleSettings& settings, const ProgressFn& progress) {
  validate(settings);
  const Material original = sim.materials()[settings.ballast];
  const double original_damping = sim.numerical_damping();
  Material lowered = original;
  lowered.friction = settings.friction;
  sim.set_material(settings.ballast, lowered);
  sim.set_numerical_damping(settings.damping);

  SettleResult r;
  r.threshold = settings.energy_ratio * moving_mass(sim) * sim.gravity().norm() * settings.clump_size;
  const double start = sim.time();
  double peak = 0, below_since = -1;
  for (;;) {
    sim.run(settings.check_every);
    r.steps += settings.check_every;
    r.time = sim.time() - start;
    r.kinetic_energy = sim.kinetic_energy();
    peak = std::max(peak, r.kinetic_energy);
    if (r.kinetic_energy > r.threshold || r.time < settings.min_time)
      below_since = -1;
    else if (below_since < 0)
      below_since = r.time;
    r.settled = below_since >= 0 && r.time - below_since >= settings.hold;
    const bool give_up = r.time >= settings.max_time;
    if (progress) {
      std::ostringstream status;
      status.precision(3);
      status << "kinetic energy " << r.kinetic_energy << " J, settled below " << r.threshold << " J";
      progress({"settling", r.time, r.steps,
                estimate_done(r.time, settings.min_time, r.kinetic_energy, peak, r.threshold), status.str()});
    }
    if (r.settled || give_up) break;
  }
  sim.set_material(settings.ballast, original);
  sim.set_numerical_damping(original_damping);
  return r;
}

}  // namespace ballast::dem
