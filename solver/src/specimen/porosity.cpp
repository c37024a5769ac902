#include "ballast/dem/specimen/porosity.h"

#include <stdexcept>
#include <string>

namespace ballast::dem {

double porosity(double solid_volume, double length, double width, double height) {
  const double bulk = length * width * height;
  if (!(length > 0) || !(width > 0) || !(height > 0) || !(solid_volume >= 0) || solid_volume > bulk)
    throw std::invalid_argument("porosity: a solid volume of " + std::to_string(solid_volume) +
                                " m3 does not fit a bulk of " + std::to_string(length) + " x " +
                                std::to_string(width) + " x " + std::to_string(height) + " m");
  return 1.0 - solid_volume / bulk;
}

double height_at_porosity(double solid_volume, double length, double width, double porosity) {
  if (!(length > 0) || !(width > 0) || !(porosity >= 0 && porosity < 1))
    throw std::invalid_argument("height at porosity: needs sizes > 0 and a porosity in [0, 1)");
  return solid_volume / (length * width * (1.0 - porosity));
}

}  // namespace ballast::dem
