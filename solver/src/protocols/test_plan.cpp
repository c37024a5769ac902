#include "ballast/dem/protocols/test_plan.h"

#include <stdexcept>

namespace ballast::dem {

namespace {

TestPlan common_plan(const Study& study, TestKind kind) {
  TestPlan plan;
  plan.kind = kind;
  plan.rate_scale = study.simulation.loading_rate_scale;
  plan.sample_interval = study.simulation.recording_interval / plan.rate_scale;
  plan.servo = servo_settings(study.simulation);
  return plan;
}

}  // namespace

nlohmann::json TestPlan::to_json() const {
  nlohmann::json j = {{"kind", ballast::to_string(kind)}, {"normal_load", normal_load}, {"plate", plate.describe()},
                      {"sample_interval", sample_interval},
                      {"servo", {{"gain", servo.gain}, {"integral_gain", servo.integral_gain},
                                 {"max_speed", servo.max_speed}, {"max_inertial_number", servo.max_inertial_number}}},
                      {"rate_scale", rate_scale}};
  if (shear) j["shear"] = {{"path", shear->path}, {"speed", shear->speed}, {"ramp", shear->ramp}};
  return j;
}

ServoSettings servo_settings(const ballast::Simulation& config) {
  return {config.servo.gain, config.servo.integral_gain, config.servo.max_speed, config.servo.max_inertial_number};
}

TestPlan compression_plan(const Study& study) {
  TestPlan plan = common_plan(study, TestKind::compression);
  const CompressionProgramme& p = study.compression;
  const double scale = plan.rate_scale;
  for (int cycle = 0; cycle < p.cycles; ++cycle) {
    for (std::size_t i = 0; i < p.levels.size(); ++i) {
      const bool long_hold = cycle == 0 || i + 1 == p.levels.size();
      plan.plate.ramp_to(p.levels[i], p.loading_rate * scale).hold((long_hold ? p.long_hold : p.hold) / scale);
    }
    const bool last = cycle + 1 == p.cycles;
    plan.plate.ramp_to(last ? 0.0 : p.unload_level, p.unloading_rate * scale).hold(p.unload_hold / scale);
  }
  return plan;
}

TestPlan shear_plan(const Study& study, double normal_load) {
  if (!(normal_load > 0)) throw std::invalid_argument("shear test: the normal load must be > 0 N");
  TestPlan plan = common_plan(study, TestKind::shear);
  plan.normal_load = normal_load;
  const double scale = plan.rate_scale;
  plan.plate.ramp_to(normal_load, study.compression.loading_rate * scale)
      .hold(study.shear.consolidation_hold / scale);
  const double speed = study.shear.speed * scale;
  plan.shear = ShearMotion{study.shear.path, speed, 2 * study.simulation.shear_ramp / speed};
  return plan;
}

}  // namespace ballast::dem
