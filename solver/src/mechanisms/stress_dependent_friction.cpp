// Stress-dependent interparticle friction (Suhr & Six 2016), the CDM's c1 and c2.
#include "ballast/dem/mechanisms/cdm_variant.h"

namespace ballast::dem {
namespace {

class StressDependentFriction final : public Mechanism {
 public:
  std::string name() const override { return "stress_dependent_friction"; }
  std::string description() const override {
    return "Stress-dependent friction. Rough rock surfaces interlock at their asperities under light "
           "contact pressure and shear them off under heavy pressure, so the friction coefficient falls "
           "with the mean pressure p on the contact disc: mu = mu0 + c1 / (1 + c2 p). Lightly loaded "
           "contacts resist sliding more than heavily loaded ones: the mobilised shear force grows less "
           "than in proportion to the normal load (the secant friction angle falls as the load rises) "
           "and dilation is stronger at low load. Compression cycles, carried by elastic contacts, "
           "hardly change. Parameters: c1 (friction added at vanishing pressure), c2 (1/pressure).";
  }
  std::vector<MechanismParameter> parameters(const ModelVariant& v) const override {
    // Typical: the friction's excess halves at a third of the contact strength (or of E/100 where the
    // ballast does not yield), c1 a third of mu0 (rough rock adds 0.1 to 0.2 to a polished mu0).
    const double strength = v.ballast.sigma_max ? *v.ballast.sigma_max : v.ballast.young / 100.0;
    return {{"c1", "dimensionless", v.ballast.friction / 3.0, 0.0, 2.0},
            {"c2", "inverse_pressure", 3.0 / strength, 0.0, 1e3 / strength}};
  }
  void apply(ModelVariant& v, std::span<const double> values) const override {
    const auto params = parameters(v);
    for (std::size_t k = 0; k < params.size(); ++k) check_range(name(), params[k], values[k]);
    if (!runs_cdm_family(v)) {
      switch_to_cdm(v);
      v.ballast.sigma_max = unreachable_sigma_max(v.ballast);
      v.ballast.beta = 0.01;  // irrelevant where nothing yields; the CDM requires beta > 0
    }
    v.ballast.c1 = values[0];
    v.ballast.c2 = values[1];
  }
  // Lightly loaded contacts' friction is mu0 + c1: the two trade off wherever few contacts are heavy.
  std::vector<std::string> partners() const override { return {"c2", "friction"}; }
};

}  // namespace

BALLAST_REGISTER_MECHANISM(StressDependentFriction);

}  // namespace ballast::dem
