#pragma once
// Materials the core tests use; each test states where its numbers come from.
#include <string>

#include "ballast/config.h"

namespace ballast::dem::testing {

inline Material make_material(const char* name, double young, double poisson, double density, double friction) {
  Material m;
  m.name.assign(name);  // assign, not '=': GCC 12 warns falsely (-Wrestrict) on the latter here
  m.young = young;
  m.poisson = poisson;
  m.density = density;
  m.friction = friction;
  return m;
}

// config/paper.json: calcite (Table 1 of the paper) and the steel of the box.
inline Material calcite() { return make_material("calcite", 60e9, 0.2, 2822.2, 0.45); }
inline Material steel() { return make_material("steel", 200e9, 0.28, 7833.34, 0.2); }

}  // namespace ballast::dem::testing
