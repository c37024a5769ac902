#include "ballast/dem/protocols/recorder.h"

#include <algorithm>
#include <cmath>

#include "ballast/dem/control/tilt_seat.h"
#include "ballast/dem/protocols/inertial_number.h"

namespace ballast::dem {

// Every channel with its schema name; one table so that sampling, saving and loading agree.
template <class Self, class Fn>
void Recorder::for_each_channel(Self& r, Fn fn) {
  fn(channel::time, r.time_);
  fn(channel::normal_force, r.normal_force_);
  fn(channel::vertical_path, r.vertical_path_);
  if (r.shear_) {
    fn(channel::shear_path, r.shear_path_);
    fn(channel::shear_force, r.shear_force_);
  }
  fn(channel::plate_tilt, r.plate_tilt_);
  fn(channel::yielding_ratio, r.yielding_ratio_);
  fn(channel::sliding_ratio, r.sliding_ratio_);
  fn(channel::mean_contact_force, r.mean_contact_force_);
  fn(channel::porosity, r.porosity_);
  fn(channel::inertial_number, r.inertial_number_);
}

Recorder::Recorder(const Simulation& sim, const Rig& rig, bool shear)
    : shear_(shear),
      plate_zero_(sim.wall_group(rig.plate).displacement.z()),
      lower_zero_(sim.wall_group(rig.lower).displacement.x()),
      last_time_(sim.time()),
      last_plate_(plate_zero_),
      last_lower_(lower_zero_) {}

void Recorder::watch(const Simulation& sim, const Rig& rig) {
  const double elapsed = sim.time() - last_time_;
  if (!(elapsed > 0)) return;
  const double plate_z = sim.wall_group(rig.plate).displacement.z();
  const double lower_x = sim.wall_group(rig.lower).displacement.x();
  const double speed = std::hypot(plate_z - last_plate_, lower_x - last_lower_) / elapsed;
  const double force = sim.wall_group(rig.plate).force.z();
  peak_inertial_ = std::max(peak_inertial_, dem::inertial_number(speed, rig.specimen_height(sim), rig.particle_size,
                                                                 force / rig.plate_area(), rig.particle_density));
  last_time_ = sim.time();
  last_plate_ = plate_z;
  last_lower_ = lower_x;
}

void Recorder::sample(const Simulation& sim, const Rig& rig) {
  watch(sim, rig);
  const WallGroup& plate = sim.wall_group(rig.plate);
  const WallGroup& upper = sim.wall_group(rig.upper);
  const double force = plate.force.z();
  const ContactStatistics stats = sim.contact_statistics();

  time_.push_back(sim.time());
  normal_force_.push_back(force);
  vertical_path_.push_back(plate_zero_ - plate.displacement.z());
  if (shear_) {
    shear_path_.push_back(sim.wall_group(rig.lower).displacement.x() - lower_zero_);
    shear_force_.push_back(upper.force.x() + plate.force.x());
  }
  plate_tilt_.push_back(tilt_of(plate).norm());
  yielding_ratio_.push_back(stats.yielding_ratio);
  sliding_ratio_.push_back(stats.sliding_ratio);
  mean_contact_force_.push_back(stats.mean_normal_force);
  porosity_.push_back(1.0 - rig.solid_volume / (rig.plate_area() * rig.specimen_height(sim)));
  inertial_number_.push_back(peak_inertial_);
  peak_inertial_ = 0;
}

Recording Recorder::recording() const {
  Recording rec;
  for_each_channel(*this, [&rec](const char* name, const std::vector<double>& values) {
    rec.set(name, expected_unit(name), values);
  });
  return rec;
}

nlohmann::json Recorder::save() const {
  nlohmann::json j = {{"shear", shear_}, {"plate_zero", plate_zero_}, {"lower_zero", lower_zero_},
                      {"last_time", last_time_}, {"last_plate", last_plate_}, {"last_lower", last_lower_},
                      {"peak_inertial", peak_inertial_}};
  for_each_channel(*this, [&j](const char* name, const std::vector<double>& values) { j["channels"][name] = values; });
  return j;
}

Recorder Recorder::load(const nlohmann::json& j) {
  Recorder r;
  r.shear_ = j.at("shear").get<bool>();
  r.plate_zero_ = j.at("plate_zero").get<double>();
  r.lower_zero_ = j.at("lower_zero").get<double>();
  r.last_time_ = j.at("last_time").get<double>();
  r.last_plate_ = j.at("last_plate").get<double>();
  r.last_lower_ = j.at("last_lower").get<double>();
  r.peak_inertial_ = j.at("peak_inertial").get<double>();
  for_each_channel(r, [&j](const char* name, std::vector<double>& values) {
    values = j.at("channels").at(name).get<std::vector<double>>();
  });
  return r;
}

}  // namespace ballast::dem
