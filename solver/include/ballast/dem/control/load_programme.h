#pragma once
// A load programme as the experiment's operator ran it (Fig. 3): ramps to force levels at a rate, and
// holds of a duration. A ramp's target runs at the programme rate but never more than `lead` ahead
// of the force the specimen actually carries, and a hold starts only when its level is reached; so
// a soft specimen that the (speed-capped) plate cannot follow delays the programme instead of
// skipping its holds. Advanced once per step by the servo; its state goes into snapshots.
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace ballast::dem {

struct LoadSegment {
  enum class Kind { ramp, hold } kind;
  double level = 0;     // N, a ramp's end
  double rate = 0;      // N/s, a ramp's speed (> 0)
  double duration = 0;  // s, a hold's
};

class LoadProgramme {
 public:
  // lead_fraction: how far a ramp's target may run ahead of the measured force, as a share of the
  // ramp's level (of its start when it unloads to zero): a hold starts with the force that close to
  // its level. Throws std::invalid_argument for a bad segment.
  explicit LoadProgramme(std::vector<LoadSegment> segments, double lead_fraction = 0.005);

  LoadProgramme& ramp_to(double level, double rate);
  LoadProgramme& hold(double duration);

  // One step of dt seconds after the specimen was measured pushing back with `measured` newtons.
  void advance(double measured, double dt);
  double target() const { return target_; }
  // N, where the programme is heading: the current ramp's end, or the force it holds.
  double level() const;
  bool finished() const { return segment_ >= segments_.size(); }
  std::size_t segment() const { return segment_; }
  bool ramping() const { return !finished() && segments_[segment_].kind == LoadSegment::Kind::ramp; }
  // s, the nominal time the rest of the programme takes (for ETAs).
  double remaining_time() const;
  const std::vector<LoadSegment>& segments() const { return segments_; }

  nlohmann::json save() const;  // the state, not the segments
  void load(const nlohmann::json& state);
  nlohmann::json describe() const;  // the segments and lead, for comparing plans

 private:
  std::vector<LoadSegment> segments_;
  double lead_fraction_;
  std::size_t segment_ = 0;
  double target_ = 0;        // N
  double ramp_from_ = 0;     // N, where the current ramp started
  double held_ = 0;          // s, into the current hold
};

}  // namespace ballast::dem
