#include "ballast/dem/geometry/clump_count.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ballast::dem {

int clump_count(double specimen_mass, double density, double clump_volume) {
  if (!(specimen_mass > 0) || !(density > 0) || !(clump_volume > 0))
    throw std::invalid_argument("clump count: mass (" + std::to_string(specimen_mass) + " kg), density (" +
                                std::to_string(density) + " kg/m3) and clump volume (" +
                                std::to_string(clump_volume) + " m3) must all be > 0");
  const long count = std::lround(specimen_mass / (density * clump_volume));
  if (count < 1)
    throw std::invalid_argument("clump count: " + std::to_string(specimen_mass) +
                                " kg is less than half a clump of " +
                                std::to_string(density * clump_volume) + " kg");
  return static_cast<int>(count);
}

}  // namespace ballast::dem
