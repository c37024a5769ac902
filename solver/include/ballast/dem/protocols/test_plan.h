#pragma once
// What a test does, from the study's configuration.
//
// Time scaling: the experiment's programme runs `loading_rate_scale` times faster: every duration
// (holds, the sampling interval) is divided by it and every rate (force ramps, the shear speed)
// multiplied by it. The recorded inertial number says whether the result is still quasi-static.
//
// Compression (Fig. 3): per cycle the plate force ramps through the levels, each held for `hold`
// (the first cycle's levels and the top level for `long_hold`), then ramps down to unload_level
// and holds it; the last cycle unloads completely and holds zero. Recorded from the start.
// Shear (Sect. 2.2): the normal load ramps up at the compression loading rate and is held for
// consolidation_hold; then the lower frame moves +x, reaching its speed after shear_ramp of path,
// until it has moved `path`. Recorded from the start of shearing; the servo holds the load all along.
#include <optional>

#include <nlohmann/json.hpp>

#include "ballast/config.h"
#include "ballast/dem/control/force_servo.h"
#include "ballast/dem/control/load_programme.h"
#include "ballast/recording.h"

namespace ballast::dem {

struct ShearMotion {
  double path = 0;   // m
  double speed = 0;  // m/s, simulated
  double ramp = 0;   // s, to reach the speed
};

struct TestPlan {
  TestKind kind = TestKind::compression;
  double normal_load = 0;               // N, shear tests only
  LoadProgramme plate{{}};              // the plate's force programme
  std::optional<ShearMotion> shear;     // the lower frame's motion once the programme is done
  double sample_interval = 0;           // s, simulated
  ServoSettings servo;
  double rate_scale = 1;                // what the experiment's rates were multiplied by

  // Everything above; a checkpoint is resumed only under an equal plan.
  nlohmann::json to_json() const;
};

ServoSettings servo_settings(const ballast::Simulation& config);
TestPlan compression_plan(const Study& study);
// Throws std::invalid_argument for a normal load <= 0.
TestPlan shear_plan(const Study& study, double normal_load);

}  // namespace ballast::dem
