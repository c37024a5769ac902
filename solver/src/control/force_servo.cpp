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
  if (!(s.max_inertial_number > 0)) throw std::invalid_argument("servo max_inertial_number must be > 0");
}

ForceServo::ForceServo(const Vec3& axis, std::shared_ptr<LoadProgramme> programme, const ServoSettings& settings,
                       const SpecimenScale& scale)
    : axis_(axis.normalized()), programme_(std::move(programme)), settings_(settings), scale_(scale) {
  if (!programme_) throw std::invalid_argument("force servo: no load programme");
  validate(settings_);
  if (!(scale_.area > 0 && scale_.start_height > 0 && scale_.size > 0 && scale_.density > 0))
    throw std::invalid_argument("force servo: the specimen scale needs a positive area, height, size and density");
}

double ForceServo::speed_cap(double force, const Vec3& displacement) const {
  if (!programme_->ramping()) return settings_.max_speed;
  // At first contact the pressure, and so the cap, would be zero: let the plate come on at the
  // pressure of a hundredth of the level it is heading for.
  const double pressure = std::max(force, 0.01 * programme_->level()) / scale_.area;
  const double height = scale_.start_height + displacement.dot(-axis_);
  const double quasi_static =
      settings_.max_inertial_number * height * std::sqrt(pressure / scale_.density) / scale_.size;
  return std::min(settings_.max_speed, quasi_static);
}

Vec3 ForceServo::velocity(const WallGroup& group, double, double dt) {
  const double force = measured_force(group);
  programme_->advance(force, dt);
  const double error = programme_->target() - force;
  if (!(group.stiffness > 0)) {  // nothing to squeeze yet: close the gap at full speed
    error_sum_ = 0;
    return error > 0 ? Vec3(settings_.max_speed * axis_) : Vec3::Zero();
  }
  const double cap = speed_cap(force, group.displacement);
  const double speed = (settings_.gain * error + settings_.integral_gain * (error_sum_ + error)) / (group.stiffness * dt);
  const double capped = std::clamp(speed, -cap, cap);
  if (capped == speed) error_sum_ += error;
  return capped * axis_;
}

nlohmann::json ForceServo::save() const { return {{"error_sum", error_sum_}, {"programme", programme_->save()}}; }

void ForceServo::load(const nlohmann::json& state) {
  error_sum_ = state.at("error_sum").get<double>();
  programme_->load(state.at("programme"));
}

}  // namespace ballast::dem
