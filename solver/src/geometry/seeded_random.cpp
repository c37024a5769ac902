#include "ballast/dem/geometry/seeded_random.h"

#include <cmath>
#include <numbers>

namespace ballast::dem {

Eigen::Quaterniond SeededRandom::orientation() {
  const double u1 = uniform(), u2 = uniform(), u3 = uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * std::numbers::pi * u2, t3 = 2.0 * std::numbers::pi * u3;
  return Eigen::Quaterniond(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3));
}

}  // namespace ballast::dem
