#pragma once
// The contact law "cdm_creep": the CDM (laws/cdm.h) whose damaged contacts keep flattening at
// constant load. After each step's CDM pass, a contact carrying force grows its radius R by
//   dR/dt = R / creep_time * (p0 / sigma_max)^creep_exponent,
// p0 the Hertz peak pressure it carries. The growth raises the permanent overlap (R - R0) beta, so
// at the same overlap the next step's force is lower: under a held load the specimen settles.
// The steep exponent confines creep to contacts near their strength (the crushed asperities), which
// is what rate-dependent asperity failure does; elastic contacts far below sigma_max do not creep.
// Times are simulated times: with the study's loading_rate_scale s the experiment's creep time is
// s x creep_time.
#include "ballast/dem/contact_law.h"

namespace ballast::dem {

struct CreepParams {
  double creep_time = 0;       // s, simulated; > 0
  double creep_exponent = 10;  // 1, >= 1
};

// Options {"creep_time": number or "0.5 s", "creep_exponent": number}; throws ConfigError naming `where`.
CreepParams parse_creep(const nlohmann::json& j, const std::string& where);

// The radius after dt of creep of a CDM contact (constants c, current radius) carrying normal_force.
double crept_radius(const PairConstants& c, double radius, double normal_force, double dt, const CreepParams& p);

}  // namespace ballast::dem
