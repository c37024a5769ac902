#include "ballast/dem/mechanisms/cdm_variant.h"

#include "ballast/dem/law_registry.h"

namespace ballast::dem {

bool runs_cdm_family(const ModelVariant& v) { return v.law == "cdm" || v.law == "cdm_creep"; }

void switch_to_cdm(ModelVariant& v) {
  if (runs_cdm_family(v)) return;
  v.law = "cdm";
  // Hertz-Mindlin's dashpot options have no CDM meaning; modifiers (rolling resistance) act on any law.
  nlohmann::json kept = nlohmann::json::object();
  for (const auto& key : registered_law_modifiers())
    if (v.law_options.contains(key)) kept[key] = v.law_options.at(key);
  v.law_options = kept;
}

bool has_damage(const ModelVariant& v) { return v.ballast.sigma_max.has_value(); }

void require_damage(const ModelVariant& v, const std::string& what) {
  if (!has_damage(v))
    throw ConfigError(what + ": the ballast '" + v.ballast.name + "' has no sigma_max (switch on contact_yielding first)");
}

double unreachable_sigma_max(const Material& ballast) {
  return 0.9 * ballast.young / (2.0 * (1.0 - ballast.poisson * ballast.poisson));
}

}  // namespace ballast::dem
