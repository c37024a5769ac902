#include "ballast/dem/control/load_programme.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ballast::dem {

namespace {

void check(const LoadSegment& s) {
  if (s.kind == LoadSegment::Kind::ramp) {
    if (!(s.rate > 0) || !std::isfinite(s.rate)) throw std::invalid_argument("load programme: a ramp needs a rate > 0");
    if (!(s.level >= 0) || !std::isfinite(s.level)) throw std::invalid_argument("load programme: a ramp level must be >= 0");
  } else if (!(s.duration >= 0) || !std::isfinite(s.duration)) {
    throw std::invalid_argument("load programme: a hold needs a duration >= 0");
  }
}

}  // namespace

LoadProgramme::LoadProgramme(std::vector<LoadSegment> segments, double lead_fraction)
    : segments_(std::move(segments)), lead_fraction_(lead_fraction) {
  if (!(lead_fraction_ > 0)) throw std::invalid_argument("load programme: the lead must be > 0");
  for (const LoadSegment& s : segments_) check(s);
}

LoadProgramme& LoadProgramme::ramp_to(double level, double rate) {
  segments_.push_back({LoadSegment::Kind::ramp, level, rate, 0});
  check(segments_.back());
  return *this;
}

LoadProgramme& LoadProgramme::hold(double duration) {
  segments_.push_back({LoadSegment::Kind::hold, 0, 0, duration});
  check(segments_.back());
  return *this;
}

void LoadProgramme::advance(double measured, double dt) {
  if (finished()) return;
  const LoadSegment& s = segments_[segment_];
  bool done = false;
  if (s.kind == LoadSegment::Kind::hold) {
    held_ += dt;
    done = held_ >= s.duration;
  } else {
    // Relative to the level, so that a hold starts within lead_fraction of it (the start when
    // unloading to zero).
    const double lead = lead_fraction_ * (s.level > 0 ? s.level : ramp_from_);
    if (s.level >= target_) {
      target_ = std::min({target_ + s.rate * dt, s.level, std::max(target_, measured + lead)});
    } else {
      target_ = std::max({target_ - s.rate * dt, s.level, std::min(target_, measured - lead)});
    }
    done = target_ == s.level;
  }
  if (done) {
    ++segment_;
    held_ = 0;
    ramp_from_ = target_;
  }
}

double LoadProgramme::level() const {
  if (finished() || segments_[segment_].kind == LoadSegment::Kind::hold) return target_;
  return segments_[segment_].level;
}

double LoadProgramme::remaining_time() const {
  double t = 0, force = target_;
  for (std::size_t k = segment_; k < segments_.size(); ++k) {
    const LoadSegment& s = segments_[k];
    if (s.kind == LoadSegment::Kind::hold) {
      t += s.duration - (k == segment_ ? held_ : 0.0);
    } else {
      t += std::abs(s.level - force) / s.rate;
      force = s.level;
    }
  }
  return t;
}

nlohmann::json LoadProgramme::save() const {
  return {{"segment", segment_}, {"target", target_}, {"ramp_from", ramp_from_}, {"held", held_}};
}

void LoadProgramme::load(const nlohmann::json& state) {
  segment_ = state.at("segment").get<std::size_t>();
  target_ = state.at("target").get<double>();
  ramp_from_ = state.at("ramp_from").get<double>();
  held_ = state.at("held").get<double>();
  if (segment_ > segments_.size()) throw std::invalid_argument("load programme: saved segment beyond the programme");
}

nlohmann::json LoadProgramme::describe() const {
  nlohmann::json segments = nlohmann::json::array();
  for (const LoadSegment& s : segments_) {
    if (s.kind == LoadSegment::Kind::ramp)
      segments.push_back({{"ramp_to", s.level}, {"rate", s.rate}});
    else
      segments.push_back({{"hold", s.duration}});
  }
  return {{"segments", segments}, {"lead_fraction", lead_fraction_}};
}

}  // namespace ballast::dem
