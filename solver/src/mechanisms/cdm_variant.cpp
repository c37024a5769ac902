#include "ballast/dem/mechanisms/cdm_variant.h"

namespace ballast::dem {

bool runs_cdm_family(const ModelVariant& v) { return v.law == "cdm" || v.law == "cdm_creep"; }

void switch_to_cdm(ModelVariant& v) {
  if (runs_cdm_family(v)) return;
  v.law = "cdm";
  v.law_options = nlohmann::json::object();  // Hertz-Mindlin's dashpot options have no CDM meaning
}

double unreachable_sigma_max(const Material& ballast) {
  return 0.9 * ballast.young / (2.0 * (1.0 - ballast.poisson * ballast.poisson));
}

}  // namespace ballast::dem
