#pragma once
// Force control of a loading plate, as YADE's KinemSimpleShearBox servo but with an integral term:
// each step the plate moves by the share `gain` of the force error divided by the summed normal
// stiffness S of its contacts, i.e. u = (gain e + integral_gain sum(e)) / (S dt), capped at max_speed.
//
// Why S and a per-step gain: in one step only the plate's own contacts respond, with stiffness S, so
// the correction is deadbeat on them whatever the specimen's stiffness is, and the specimen's
// stiffness can change 100-fold between virgin loading and unloading (half-scale-trial.md) without
// retuning. The engine reports S as the sum of the laws' secant kn: for Hertz the true tangent is
// 1.5 kn, for a yielding CDM contact it is about 0.1-0.5 kn, so the error shrinks per step by
// 1 - gain * (0.1 ... 1.5); any gain below 1.33 is stable, 0.5 leaves a wide margin.
// The integral term removes the steady lag behind ramps and dilation; it is frozen while the speed
// is capped (no wind-up) and cleared while the plate touches nothing (it then approaches at max_speed).
#include <memory>

#include "ballast/dem/control/load_schedule.h"
#include "ballast/dem/model/walls.h"

namespace ballast::dem {

struct ServoSettings {
  double gain = 0.5;            // 1, share of the error corrected per step through S
  double integral_gain = 0.01;  // 1, per step, on the summed error
  double max_speed = 0.05;      // m/s
};

// Throws std::invalid_argument naming the bad setting.
void validate(const ServoSettings& s);

class ForceServo final : public WallDriver {
 public:
  // axis: the unit direction in which the plate moves to push on the specimen.
  ForceServo(const Vec3& axis, std::shared_ptr<const LoadSchedule> target, const ServoSettings& settings);

  Vec3 velocity(const WallGroup& group, double time, double dt) override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& state) override;

  // N, the force the specimen exerts against the axis (positive when pressed).
  double measured_force(const WallGroup& group) const { return -group.force.dot(axis_); }
  double target(double time) const { return target_->force(time); }

 private:
  Vec3 axis_;
  std::shared_ptr<const LoadSchedule> target_;
  ServoSettings settings_;
  double error_sum_ = 0;  // N, sum over steps of the force error
};

}  // namespace ballast::dem
