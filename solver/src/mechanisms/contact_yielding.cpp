// Contact yielding: the Conical Damage Model (Harkness et al. 2016, Suhr & Six 2017), the
// mechanism the paper concludes on.
#include "ballast/dem/mechanisms/cdm_variant.h"

namespace ballast::dem {
namespace {

class ContactYielding final : public Mechanism {
 public:
  std::string name() const override { return "contact_yielding"; }
  std::string description() const override {
    return "Contact yielding (Conical Damage Model). Real ballast contacts are asperities and edges "
           "that crush once the contact pressure reaches the rock's strength. A contact whose Hertz peak "
           "pressure would exceed sigma_max flattens instead: its radius of curvature grows so that the "
           "pressure stays at sigma_max, at the price of a permanent overlap (beta times the radius "
           "increase). The specimen softens as the load approaches a level it has not carried before "
           "(loading curves flatten at the top, settlement between cycles grows), keeps its stiff "
           "elastic unloading, and the softer, damaged contacts lower the initial slope of the shear "
           "force. Parameters: sigma_max (pressure), beta (the cone's height loss per radius growth).";
  }
  std::vector<MechanismParameter> parameters(const ModelVariant& v) const override {
    const double e = v.ballast.young;
    // Typical values: the paper's first try (Sect. 4), sigma_max = E/100 and beta = 0.01.
    return {{"sigma_max", "pressure", e / 100.0, e / 1e4, unreachable_sigma_max(v.ballast), -1.0},
            {"beta", "dimensionless", 0.01, 1e-4, 0.2}};
  }
  void apply(ModelVariant& v, std::span<const double> values) const override {
    const auto params = parameters(v);
    for (std::size_t k = 0; k < params.size(); ++k) check_range(name(), params[k], values[k]);
    switch_to_cdm(v);
    v.ballast.sigma_max = values[0];
    v.ballast.beta = values[1];
  }
  // The Young's modulus a model was fitted with elsewhere is too high once contacts yield (the
  // paper's two sets: 150 GPa without yielding, 60 GPa with it); beta sets how much a yield costs.
  std::vector<std::string> partners() const override { return {"beta", "young"}; }
};

}  // namespace

BALLAST_REGISTER_MECHANISM(ContactYielding);

}  // namespace ballast::dem
