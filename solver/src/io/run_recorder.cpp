#include "ballast/dem/io/run_recorder.h"

#include <stdexcept>

#include "ballast/version.h"

namespace ballast::dem {

void RunRecorder::add(const std::string& name, const std::string& unit, double value) {
  auto [it, fresh] = channels_.try_emplace(name, unit, std::vector<double>{});
  if (fresh) {
    order_.push_back(name);
    it->second.second.assign(rows_, 0.0);  // a group added mid-run reads zero before it existed
  }
  it->second.second.push_back(value);
}

void RunRecorder::record(const Simulation& sim) {
  const ContactStatistics st = sim.contact_statistics();
  add(channel::time, "s", sim.time());
  add("kinetic_energy", "J", sim.kinetic_energy());
  add("contacts", "1", static_cast<double>(st.contacts));
  add(channel::sliding_ratio, "1", st.sliding_ratio);
  add(channel::yielding_ratio, "1", st.yielding_ratio);
  add(channel::mean_contact_force, "N", st.mean_normal_force);
  static const char* axes[] = {"x", "y", "z"};
  for (const WallGroup& g : sim.wall_groups())
    for (int a = 0; a < 3; ++a) {
      add(g.name + "_force_" + axes[a], "N", g.force[a]);
      add(g.name + "_displacement_" + axes[a], "m", g.displacement[a]);
    }
  ++rows_;
}

nlohmann::json RunRecorder::save() const {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& name : order_) {
    const auto& [unit, values] = channels_.at(name);
    j.push_back({{"name", name}, {"unit", unit}, {"values", values}});
  }
  return j;
}

void RunRecorder::load(const nlohmann::json& j) {
  order_.clear();
  channels_.clear();
  rows_ = 0;
  for (const auto& c : j) {
    const auto name = c.at("name").get<std::string>();
    order_.push_back(name);
    channels_[name] = {c.at("unit").get<std::string>(), c.at("values").get<std::vector<double>>()};
    rows_ = channels_[name].second.size();
  }
}

Recording RunRecorder::recording(const nlohmann::json& parameters, const std::string& note) const {
  Recording rec;
  rec.meta.source = Source::simulation;
  rec.meta.parameters = parameters;
  rec.meta.code_version = code_version();
  rec.meta.note = note;
  for (const auto& name : order_) {
    const auto& [unit, values] = channels_.at(name);
    rec.set(name, unit, values);
  }
  return rec;
}

}  // namespace ballast::dem
