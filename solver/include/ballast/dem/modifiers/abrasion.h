#pragma once
// Abrasion, the law modifier "abrasion": sliding wears the asperities and edges of a damaged (CDM)
// contact flat. While a contact slides at its Coulomb cap, its equivalent radius R grows with the
// distance slid,
//   dR / R = ds / wear_length,
// so over one wear length of sliding R grows by a factor e. At the cap the frictional work is
// mu F_n ds, so the wear follows the frictional work per unit of the contact's load. A larger R
// costs the CDM's permanent overlap (R - R0) beta: at the same overlap the worn contact carries less,
// and the specimen stops lifting over it. Contacts that do not slide or carry no force, and pairs
// without the CDM's beta (a Hertz-Mindlin pair), are left alone.
#include "ballast/dem/contact_law.h"

namespace ballast::dem {

struct AbrasionParams {
  double wear_length = 0;  // m, > 0
};

// Options {"wear_length": number (m) or "10 mm"}; throws ConfigError naming `where`.
AbrasionParams parse_abrasion(const nlohmann::json& j, const std::string& where);

// The radius after a step that slid ds (m) on a contact of constants c with flags s, carrying
// normal_force (a contact inside its permanent overlap carries none and keeps its old flags).
double worn_radius(const PairConstants& c, const ContactState& s, double normal_force, double ds,
                   const AbrasionParams& p);

}  // namespace ballast::dem
