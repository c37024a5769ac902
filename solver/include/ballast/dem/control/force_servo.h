#pragma once
// Force control of a loading plate, as YADE's KinemSimpleShearBox servo but with an integral term:
// each step the plate moves by the share `gain` of the force error divided by the summed normal
// stiffness S of its contacts, i.e. u = (gain e + integral_gain sum(e)) / (S dt), within a speed cap.
//
// Why S and a per-step gain: in one step only the plate's own contacts respond, with stiffness S, so
// the correction is deadbeat on them whatever the specimen's stiffness is, and the specimen's
// stiffness can change 100-fold between virgin loading and unloading (half-scale-trial.md) without
// retuning. The engine reports S as the sum of the laws' secant kn: for Hertz the true tangent is
// 1.5 kn (also for an unloading CDM contact), for a yielding one it is about 0.1-0.5 kn, so the
// error shrinks per step by 1 - gain * (0.1 ... 1.5); any gain below 1.33 is stable, and 0.6 leaves
// a tenth of the error on elastic contacts after one step (2/3 would be deadbeat on them).
// The integral term removes the steady lag behind ramps and dilation. With a = k_true / S the error
// obeys e'' = (2 - a (gain + integral_gain)) e' - (1 - a gain) e, whose roots stay real (no
// ringing, at most one small overshoot) for a >= 4 integral_gain / (gain + integral_gain)^2: 0.011
// for 0.6 and 0.001, i.e. down to contacts 90 times softer than reported. It is frozen while the speed
// is capped (no wind-up) and cleared while the plate touches nothing (it then closes the gap at
// max_speed: there is nothing to disturb).
//
// The cap is max_speed, and while the programme ramps also the speed at which the specimen's
// inertial number (protocols/inertial_number.h) would reach max_inertial_number at the present
// pressure, so that a soft virgin specimen is squeezed quasi-statically (the load programme then
// waits for it). In holds, and under the constant load of a shear test, it is max_speed alone: the
// plate must then follow a specimen that gives way, and it does not drive the deformation.
#include <memory>

#include "ballast/dem/control/load_programme.h"
#include "ballast/dem/model/walls.h"

namespace ballast::dem {

struct ServoSettings {
  double gain = 0.6;                   // 1, share of the error corrected per step through S
  double integral_gain = 0.001;        // 1, per step, on the summed error
  double max_speed = 0.4;              // m/s
  double max_inertial_number = 1e-3;   // 1
};

// Throws std::invalid_argument naming the bad setting.
void validate(const ServoSettings& s);

// What the inertial-number cap needs to know about the specimen.
struct SpecimenScale {
  double area = 0;          // m2, of the plate
  double start_height = 0;  // m, plate above the floor where the group's displacement is zero
  double size = 0;          // m, particle size d
  double density = 0;       // kg/m3, particle density
};

class ForceServo final : public WallDriver {
 public:
  // axis: the unit direction in which the plate moves to push on the specimen (here -z).
  ForceServo(const Vec3& axis, std::shared_ptr<LoadProgramme> programme, const ServoSettings& settings,
             const SpecimenScale& scale);

  Vec3 velocity(const WallGroup& group, double time, double dt) override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& state) override;

  // N, the force the specimen exerts against the axis (positive when pressed).
  double measured_force(const WallGroup& group) const { return -group.force.dot(axis_); }
  const LoadProgramme& programme() const { return *programme_; }
  // m/s, the cap at this force and plate displacement in the programme's present segment.
  double speed_cap(double force, const Vec3& displacement) const;

 private:
  Vec3 axis_;
  std::shared_ptr<LoadProgramme> programme_;
  ServoSettings settings_;
  SpecimenScale scale_;
  double error_sum_ = 0;  // N, sum over steps of the force error
};

}  // namespace ballast::dem
