#include "ballast/dem/control/force_servo.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ballast::dem {

void validate(const ServoSettings& s) {
  if (!(s.gain > 0 && s.gain < 4.0 / 3.0))
    throw std::invalid_argument("servo gain must lie in (0, 4/3) to stay stable on Hertz contacts");
  if (!(s.integral_gain >= 0 && s.integral_gain < s.gain))
    throw std::invalid_argument("servo integral_gain must lie in [0, gain)");
  if (!(s.max_speed > 0) || !std::isfinite(s.max_speed))
    throw std::invalid_argument("servo max_speed must be a positive speed");
}

ForceServo::ForceServo(const Vec3& axis, std::shared_ptr<const LoadSchedule> target, const ServoSettings& settings)
    : axis_(axis.normalized()), target_(std::move(target)), settings_(settings) {
  if (!target_) throw std::invalid_argument("force servo: no target schedule");
  validate(settings_);
}

Vec3 ForceServo::velocity(const WallGroup& group, double time, double dt) {
  const double error = target_->force(time) - measured_force(group);
  if (!(group.stiffness > 0)) {
    error_sum_ = 0;
    return error > 0 ? Vec3(settings_.max_speed * axis_) : Vec3::Zero();
  }
  const double speed = (settings_.gain * error + settings_.integral_gain * (error_sum_ + error)) / (group.stiffness * dt);
  const double capped = std::clamp(speed, -settings_.max_speed, settings_.max_speed);
  if (capped == speed) error_sum_ += error;
  return capped * axis_;
}

nlohmann::json ForceServo::save() const { return {{"error_sum", error_sum_}}; }

void ForceServo::load(const nlohmann::json& state) { error_sum_ = state.at("error_sum").get<double>(); }

}  // namespace ballast::dem
