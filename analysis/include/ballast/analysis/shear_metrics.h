#pragma once
// The direct shear test's characteristics (paper Sect. 4, Tables 3 and 4), in SI units.
#include <span>
#include <vector>

namespace ballast::analysis {

struct ShearWindow {
  double lo = 15e-3;  // m of shear path (paper: 15 to 25 mm)
  double hi = 25e-3;
};

// Dilation, positive when the specimen grows: minus the settlement since the first sample.
std::vector<double> dilation_of(std::span<const double> vertical_path);

// psi [rad]: arctan of the least-squares slope of dilation over shear path inside the window.
double dilation_angle(std::span<const double> shear_path, std::span<const double> dilation,
                      const ShearWindow& window = {});

// phi [rad]: arctan(median shear force inside the window / normal load), zero cohesion.
double secant_friction_angle(std::span<const double> shear_path, std::span<const double> shear_force,
                             double normal_load, const ShearWindow& window = {});

}  // namespace ballast::analysis
