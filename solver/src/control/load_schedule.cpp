#include "ballast/dem/control/load_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ballast::dem {

LoadSchedule::LoadSchedule(std::vector<LoadPoint> points) : points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("load schedule: no points");
  for (std::size_t k = 1; k < points_.size(); ++k)
    if (!(points_[k].time >= points_[k - 1].time))
      throw std::invalid_argument("load schedule: time decreases at point " + std::to_string(k));
}

double LoadSchedule::force(double time) const {
  if (time <= points_.front().time) return points_.front().force;
  if (time >= points_.back().time) return points_.back().force;
  const auto after = std::upper_bound(points_.begin(), points_.end(), time,
                                      [](double t, const LoadPoint& p) { return t < p.time; });
  const LoadPoint& b = *after;
  const LoadPoint& a = *(after - 1);
  if (b.time == a.time) return b.force;
  return a.force + (b.force - a.force) * (time - a.time) / (b.time - a.time);
}

LoadSchedule& LoadSchedule::ramp_to(double force, double rate) {
  if (!(rate > 0) || !std::isfinite(rate)) throw std::invalid_argument("load schedule: a ramp needs a rate > 0");
  const LoadPoint& last = points_.back();
  points_.push_back({last.time + std::abs(force - last.force) / rate, force});
  return *this;
}

LoadSchedule& LoadSchedule::hold(double duration) {
  if (!(duration >= 0)) throw std::invalid_argument("load schedule: a hold needs a duration >= 0");
  const LoadPoint& last = points_.back();
  points_.push_back({last.time + duration, last.force});
  return *this;
}

}  // namespace ballast::dem
