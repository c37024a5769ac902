#pragma once
// Mechanisms that act on the Conical Damage Model's contacts share one step: make the variant run a
// CDM-family law. A Hertz-Mindlin variant becomes the plain CDM; a CDM-family law stays as it is.
#include "ballast/dem/mechanisms/mechanism.h"

namespace ballast::dem {

bool runs_cdm_family(const ModelVariant& v);  // "cdm" or "cdm_creep"
void switch_to_cdm(ModelVariant& v);
// sigma_max so high that no contact of this ballast reaches it (0.9 of its own pair's E*): the CDM
// then behaves as Hertz-Mindlin with Mindlin's G*, which is what friction-only variants need.
double unreachable_sigma_max(const Material& ballast);

// Mechanisms that change damaged contacts (creep, abrasion) need a ballast that yields.
bool has_damage(const ModelVariant& v);
// Throws ConfigError "<what>: the ballast '<name>' has no sigma_max (switch on contact_yielding first)".
void require_damage(const ModelVariant& v, const std::string& what);

}  // namespace ballast::dem
