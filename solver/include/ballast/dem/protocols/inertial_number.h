#pragma once
// I = strain_rate d / sqrt(p / rho) (GDR MiDi 2004; dem-engines.md 2.6): below 1e-3 a granular test
// is quasi-static. For the box: strain rate = the frames' and plate's relative speed over the
// specimen height (the whole height shears: a shear band is about ten grains wide, the box is eight
// clumps tall), d = the longest clump axis and p = the plate's normal force over the box area,
// all of them the choices that make I larger rather than smaller.
#include <cmath>

namespace ballast::dem {

// 0 where the plate carries nothing: without pressure there is no quasi-static state to depart from.
inline double inertial_number(double speed, double height, double size, double pressure, double density) {
  if (!(pressure > 0) || !(height > 0)) return 0.0;
  return speed / height * size / std::sqrt(pressure / density);
}

}  // namespace ballast::dem
