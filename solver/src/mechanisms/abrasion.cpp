// Abrasion and edge breakage of sliding contacts (the law modifier of modifiers/abrasion.h).
#include "ballast/dem/mechanisms/cdm_variant.h"

namespace ballast::dem {
namespace {

class Abrasion final : public Mechanism {
 public:
  std::string name() const override { return "abrasion"; }
  std::string description() const override {
    return "Abrasion and edge breakage. Where stones slide over each other, their edges chip and their "
           "asperities grind flat, and a flattened contact no longer lifts the stone above it. Each "
           "sliding contact of the CDM grows its radius as it slides, by a factor e per wear_length of "
           "sliding (so with the frictional work per unit of its load), at the cost of the CDM's "
           "permanent overlap. It acts where contacts slide: in shear the dilation weakens and starts "
           "later as the path grows, and the mobilised force falls with it, most at high normal load "
           "where the sliding contacts carry most; in compression, where few contacts slide, the "
           "cycles hardly change. Parameter: wear_length (m; shorter is stronger).";
  }
  bool applicable(const ModelVariant& v) const override { return has_damage(v); }
  std::vector<MechanismParameter> parameters(const ModelVariant&) const override {
    // Typical: 10 mm, a sliding contact's radius grows by two thirds over a 5 mm shear path; a
    // wear length of the order of the stones' own size.
    return {{"wear_length", "length", 10e-3, 1e-4, 10.0, -1.0}};
  }
  void apply(ModelVariant& v, std::span<const double> values) const override {
    check_range(name(), parameters(v)[0], values[0]);
    require_damage(v, "abrasion wears the CDM's contacts");
    v.law_options["abrasion"] = {{"wear_length", values[0]}};
  }
};

}  // namespace

BALLAST_REGISTER_MECHANISM(Abrasion);

}  // namespace ballast::dem
