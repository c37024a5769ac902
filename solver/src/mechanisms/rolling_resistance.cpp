// Rolling resistance as a stand-in for angularity (the law modifier of modifiers/rolling_resistance.h).
#include "ballast/dem/mechanisms/mechanism.h"

namespace ballast::dem {
namespace {

class RollingResistance final : public Mechanism {
 public:
  std::string name() const override { return "rolling_resistance"; }
  std::string description() const override {
    return "Rolling resistance. Crushed rock is angular: two stones in contact touch over a face or an "
           "edge and cannot roll over each other as spheres do without first lifting that face, while "
           "a clump of three spheres still rolls too easily. A rolling moment at every contact, a "
           "spring on the relative rotation capped at mu_r R F_n, stands in for that angularity. It "
           "acts where particles rotate: in shear the mobilised force and the friction angle rise and "
           "the specimen dilates earlier and more, at every normal load alike; in compression, where "
           "particles barely turn, the loading and unloading slopes stiffen a little and the "
           "settlement between cycles falls. Parameter: coefficient mu_r (rolling friction, "
           "dimensionless; the moment's cap over R F_n).";
  }
  std::vector<MechanismParameter> parameters(const ModelVariant&) const override {
    // Typical: 0.1, the middle of the values that calibrations of angular gravel with spheres or
    // clumps end at (0.05-0.3); the modifier refuses above 0.4 (its time-step bound).
    return {{"coefficient", "dimensionless", 0.1, 0.0, 0.4}};
  }
  void apply(ModelVariant& v, std::span<const double> values) const override {
    check_range(name(), parameters(v)[0], values[0]);
    v.law_options["rolling_resistance"] = {{"coefficient", values[0]}};
  }
  // Both raise the mobilised shear force; only the dilation and the fluctuations tell them apart.
  std::vector<std::string> partners() const override { return {"friction"}; }
};

}  // namespace

BALLAST_REGISTER_MECHANISM(RollingResistance);

}  // namespace ballast::dem
