// Compliance of the loading frame, a spring in series with the plate (frame_deflection.h).
#include "ballast/dem/mechanisms/mechanism.h"

namespace ballast::dem {
namespace {

class FrameCompliance final : public Mechanism {
 public:
  std::string name() const override { return "frame_compliance"; }
  std::string description() const override {
    return "Compliance of the loading frame. The hydraulic arm, the load cell and the box deflect "
           "under load like a spring in series with the specimen, and the position sensors, mounted on "
           "the frame, add that deflection (compliance x force) to the path they report. Every branch "
           "of the force-path curve, loading and unloading alike, becomes softer by the same amount "
           "(1/B_measured = 1/B_specimen + compliance), without any change to settlement, holds or the "
           "shape of the curves; in shear the normal force is held, so only its fluctuations show. "
           "Parameter: compliance (m/N).";
  }
  std::vector<MechanismParameter> parameters(const ModelVariant&) const override {
    // Typical: a stiff testing frame, 1e9 N/m (1 um/kN), a few times stiffer than ballast specimens.
    return {{"compliance", "compliance", 1e-9, 0.0, 1e-6}};
  }
  void apply(ModelVariant& v, std::span<const double> values) const override {
    check_range(name(), parameters(v)[0], values[0]);
    v.frame_compliance = values[0];
  }
  // A modulus fitted to the reported slopes without the frame's spring is too soft by it.
  std::vector<std::string> partners() const override { return {"young"}; }
};

}  // namespace

BALLAST_REGISTER_MECHANISM(FrameCompliance);

}  // namespace ballast::dem
