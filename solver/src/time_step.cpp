#include "ballast/dem/time_step.h"

#include <cmath>
#include <numbers>

namespace ballast::dem {

double rayleigh_time_step(double radius, const Material& m) {
  const double g = m.young / (2.0 * (1.0 + m.poisson));
  return std::numbers::pi * radius * std::sqrt(m.density / g) / (0.1631 * m.poisson + 0.8766);
}

double p_wave_time_step(double radius, const Material& m) { return radius / std::sqrt(m.young / m.density); }

}  // namespace ballast::dem
