#include "ballast/recording.h"

#include <algorithm>
#include <map>

namespace ballast {

std::string expected_unit(const std::string& name) {
  static const std::map<std::string, std::string> units = {
      {channel::time, "s"},
      {channel::normal_force, "N"},
      {channel::vertical_path, "m"},
      {channel::shear_path, "m"},
      {channel::shear_force, "N"},
      {channel::plate_tilt, "rad"},
      {channel::yielding_ratio, "1"},
      {channel::sliding_ratio, "1"},
      {channel::mean_contact_force, "N"},
      {channel::porosity, "1"},
      {channel::inertial_number, "1"},
  };
  auto it = units.find(name);
  return it == units.end() ? std::string() : it->second;
}

std::string to_string(Source s) {
  switch (s) {
    case Source::experiment: return "experiment";
    case Source::surrogate: return "surrogate";
    case Source::simulation: return "simulation";
  }
  return "?";
}

Source source_from_string(const std::string& s) {
  if (s == "experiment") return Source::experiment;
  if (s == "surrogate") return Source::surrogate;
  if (s == "simulation") return Source::simulation;
  throw SchemaError("unknown recording source '" + s + "' (expected experiment, surrogate or simulation)");
}

std::string to_string(TestKind k) { return k == TestKind::compression ? "compression" : "shear"; }

TestKind test_kind_from_string(const std::string& s) {
  if (s == "compression") return TestKind::compression;
  if (s == "shear") return TestKind::shear;
  throw SchemaError("unknown test kind '" + s + "' (expected compression or shear)");
}

void Recording::set(const std::string& name, const std::string& unit, std::vector<double> values) {
  if (name.empty() || name.find('/') != std::string::npos)
    throw SchemaError("channel name '" + name + "' is empty or contains '/'");
  const std::string want = expected_unit(name);
  if (!want.empty() && unit != want)
    throw SchemaError("channel '" + name + "' must be in '" + want + "', got '" + unit + "'");
  auto it = std::find_if(channels_.begin(), channels_.end(),
                         [&](const Channel& c) { return c.name == name; });
  const bool replaces_only = it != channels_.end() && channels_.size() == 1;
  if (!channels_.empty() && !replaces_only && values.size() != length())
    throw SchemaError("channel '" + name + "' has " + std::to_string(values.size()) +
                      " samples, the recording has " + std::to_string(length()));
  if (it != channels_.end()) {
    it->unit = unit;
    it->values = std::move(values);
  } else {
    channels_.push_back(Channel{name, unit, std::move(values)});
  }
}

bool Recording::has(const std::string& name) const {
  return std::any_of(channels_.begin(), channels_.end(), [&](const Channel& c) { return c.name == name; });
}

const Channel& Recording::channel(const std::string& name) const {
  for (const auto& c : channels_)
    if (c.name == name) return c;
  std::string names;
  for (const auto& c : channels_) names += (names.empty() ? "" : ", ") + c.name;
  throw SchemaError("recording has no channel '" + name + "' (it has: " + names + ")");
}

}  // namespace ballast
