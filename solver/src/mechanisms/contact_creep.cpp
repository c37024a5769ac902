// Time-dependent contact creep during holds (the "cdm_creep" law).
#include "ballast/dem/mechanisms/cdm_variant.h"

namespace ballast::dem {
namespace {

class ContactCreep final : public Mechanism {
 public:
  std::string name() const override { return "contact_creep"; }
  std::string description() const override {
    return "Contact creep. Crushed asperities of rock do not fail at once: micro-cracks grow with time, "
           "so a contact held near its strength keeps flattening at constant load. Each damaged contact "
           "of the CDM grows its radius at a rate (R / creep_time) (p0 / sigma_max)^10, which lowers its "
           "force at fixed overlap. Under a held load the specimen keeps settling: the vertical path "
           "creeps during every hold, most at the top load, and the settlement between cycles grows, "
           "while the slopes of the loading and unloading branches stay as they were. Parameter: "
           "creep_time (simulated seconds; shorter is stronger).";
  }
  bool applicable(const ModelVariant& v) const override { return has_damage(v); }
  std::vector<MechanismParameter> parameters(const ModelVariant&) const override {
    // Typical: a damaged contact's radius grows by a tenth of a percent per millisecond at its strength.
    return {{"creep_time", "time", 1.0, 1e-3, 1e3, -1.0}};
  }
  void apply(ModelVariant& v, std::span<const double> values) const override {
    check_range(name(), parameters(v)[0], values[0]);
    require_damage(v, "contact creep acts on the CDM's damaged contacts");
    v.law = "cdm_creep";
    v.law_options["creep_time"] = values[0];
  }
};

}  // namespace

BALLAST_REGISTER_MECHANISM(ContactCreep);

}  // namespace ballast::dem
