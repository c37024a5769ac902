#pragma once
// A kinematic frame (the lower half of the shear box): at rest until `start`, then its speed rises
// linearly over `ramp` seconds to `speed`, and it stops at `stop`. The ramp spares the plate servo
// a step change of the dilation rate. A pure function of time: nothing to save in snapshots.
#include "ballast/dem/model/walls.h"

namespace ballast::dem {

struct VelocityRamp {
  Vec3 direction = Vec3::UnitX();  // unit
  double speed = 0;                // m/s
  double start = 0;                // s
  double ramp = 0;                 // s
  double stop = 0;                 // s

  // The profile that has moved `path` metres when it stops.
  static VelocityRamp covering(const Vec3& direction, double path, double speed, double start, double ramp);
  Vec3 velocity(double time) const;
};

class RampedVelocity final : public WallDriver {
 public:
  explicit RampedVelocity(const VelocityRamp& profile);
  Vec3 velocity(const WallGroup&, double time, double) override { return profile_.velocity(time); }
  const VelocityRamp& profile() const { return profile_; }

 private:
  VelocityRamp profile_;
};

}  // namespace ballast::dem
