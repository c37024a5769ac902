// Tilt of the loading plate: the plate sits on a seat that lets it turn (control/tilt_seat.h).
#include "ballast/dem/mechanisms/mechanism.h"

namespace ballast::dem {
namespace {

class PlateTilt final : public Mechanism {
 public:
  std::string name() const override { return "plate_tilt"; }
  std::string description() const override {
    return "Tilt of the loading plate. The plate is pressed by a hydraulic arm through a joint that "
           "is not perfectly stiff against rotation, so where the ballast under it is unevenly stiff "
           "the plate turns towards the softer side instead of staying level. The plate then rests on "
           "fewer, more evenly loaded stones: the path measured at its centre grows faster at first "
           "(a softer initial path and lower loading slopes at low force), and in shear the plate "
           "rocks as the force chains rotate, which lets the specimen dilate less. The effect fades "
           "as the load rises and the support evens out. Parameter: compliance (rad/(N m)) of the "
           "seat's rotational spring; 0 keeps the plate level.";
  }
  std::vector<MechanismParameter> parameters(const ModelVariant&) const override {
    // Typical: 1e-4 rad/(N m), a seat as stiff against turning as a 0.1 m wide plate on contacts of
    // about 1e6 N/m (10 kN m/rad / 100 ...): of the order of the specimens' own rotational stiffness.
    return {{"compliance", "rotational_compliance", 1e-4, 0.0, 1.0}};
  }
  void apply(ModelVariant& v, std::span<const double> values) const override {
    check_range(name(), parameters(v)[0], values[0]);
    v.plate_tilt_compliance = values[0];
  }
};

}  // namespace

BALLAST_REGISTER_MECHANISM(PlateTilt);

}  // namespace ballast::dem
