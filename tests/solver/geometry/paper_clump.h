#pragma once
// The paper's clump (Sect. 3.1): spheres of radii 7, 5.8 and 5 mm in a triangle, touching pairwise:
// |AB| = 7 + 5.8, |AC| = 7 + 5, |BC| = 5.8 + 5 mm, with C rounded to 1e-6 mm.
#include <vector>

#include "ballast/config.h"

namespace ballast::dem::testing {

inline std::vector<Sphere> paper_clump() {
  return {{{0.0, 0.0, 0.0}, 7.0e-3}, {{12.8e-3, 0.0, 0.0}, 5.8e-3}, {{7.46875e-3, 9.392433e-3, 0.0}, 5.0e-3}};
}

}  // namespace ballast::dem::testing
