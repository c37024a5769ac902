#pragma once
// A target force over simulated time: straight segments between (time, force) points, constant
// after the last. Being a pure function of time, it needs nothing in a snapshot to resume.
#include <span>
#include <vector>

namespace ballast::dem {

struct LoadPoint {
  double time;   // s, simulated
  double force;  // N
};

class LoadSchedule {
 public:
  LoadSchedule() = default;
  // Times must not decrease; throws std::invalid_argument otherwise or when empty.
  explicit LoadSchedule(std::vector<LoadPoint> points);

  double force(double time) const;
  double end_time() const { return points_.back().time; }
  std::span<const LoadPoint> points() const { return points_; }

  // Appends a ramp to `force` at `rate` (N/s, > 0) and a hold of `hold` seconds; starts at (0, 0).
  LoadSchedule& ramp_to(double force, double rate);
  LoadSchedule& hold(double duration);

 private:
  std::vector<LoadPoint> points_{{0.0, 0.0}};
};

}  // namespace ballast::dem
