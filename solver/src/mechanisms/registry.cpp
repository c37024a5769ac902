#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "ballast/dem/mechanisms/mechanism.h"

namespace ballast::dem {
namespace {

// A function-local map: registrations run from other files' static initialisers.
std::map<std::string, std::unique_ptr<Mechanism>>& catalogue() {
  static std::map<std::string, std::unique_ptr<Mechanism>> known;
  return known;
}

std::string known_names() {
  std::string names;
  for (const auto& [name, m] : catalogue()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

}  // namespace

double parse_parameter(const nlohmann::json& value, const std::string& dimension, const std::string& where) {
  // Dimensions the configuration loader lacks, with their units.
  static const std::map<std::string, std::map<std::string, double>> extra = {
      {"compliance", {{"m/N", 1.0}, {"um/kN", 1e-9}, {"mm/kN", 1e-6}}},
      {"rotational_compliance", {{"rad/(N m)", 1.0}, {"mrad/(kN m)", 1e-6}, {"urad/(N m)", 1e-6}}}};
  const auto units = extra.find(dimension);
  if (units == extra.end()) return parse_quantity(value, dimension, where);
  std::string known;
  for (const auto& [unit, factor] : units->second) known += (known.empty() ? "" : ", ") + unit;
  if (value.is_number()) return value.get<double>();
  if (!value.is_string())
    throw ConfigError(where + ": expected a number or a string with a unit of " + dimension + " (" + known + ")");
  const std::string text = value.get<std::string>();
  const auto space = text.find(' ');
  double number = 0;
  std::istringstream in(text.substr(0, space));
  in >> number;
  const auto found = space == std::string::npos ? units->second.end() : units->second.find(text.substr(space + 1));
  if (in.fail() || !in.eof() || found == units->second.end())
    throw ConfigError(where + ": expected a number with a unit of " + dimension + " (" + known + "), got '" + text + "'");
  return number * found->second;
}

nlohmann::json ModelVariant::to_json() const {
  nlohmann::json m = {{"name", ballast.name},         {"young", ballast.young},     {"poisson", ballast.poisson},
                      {"friction", ballast.friction}, {"density", ballast.density}, {"c1", ballast.c1},
                      {"c2", ballast.c2}};
  if (ballast.sigma_max) m["sigma_max"] = *ballast.sigma_max;
  if (ballast.beta) m["beta"] = *ballast.beta;
  return {{"ballast", m},
          {"law", law},
          {"law_options", law_options},
          {"frame_compliance", frame_compliance},
          {"plate_tilt_compliance", plate_tilt_compliance}};
}

const ModelParameter& find_model_parameter(const std::string& name) {
  // Ranges: what rock and its surfaces span (Young's modulus of ballast rock 20-100 GPa, left wide
  // for small boxes' effective values; friction from polished to interlocked), not a prior.
  static const std::vector<ModelParameter> known = {{"young", "pressure", &Material::young, 1e9, 1e12},
                                                    {"friction", "dimensionless", &Material::friction, 0.05, 1.5}};
  const auto found = std::find_if(known.begin(), known.end(), [&](const ModelParameter& p) { return p.name == name; });
  if (found != known.end()) return *found;
  std::string names;
  for (const auto& p : known) names += (names.empty() ? "" : ", ") + p.name;
  throw ConfigError("unknown model parameter '" + name + "' (known: " + names + ")");
}

bool register_mechanism(std::unique_ptr<Mechanism> m) {
  const std::string name = m->name();
  if (!catalogue().emplace(name, std::move(m)).second)
    throw std::logic_error("mechanism '" + name + "' is registered twice");
  return true;
}

const Mechanism& find_mechanism(const std::string& name) {
  const auto found = catalogue().find(name);
  if (found == catalogue().end())
    throw ConfigError("unknown mechanism '" + name + "' (known: " + known_names() + ")");
  return *found->second;
}

std::vector<const Mechanism*> registered_mechanisms() {
  std::vector<const Mechanism*> all;
  for (const auto& [name, m] : catalogue()) all.push_back(m.get());
  return all;
}

std::vector<double> typical_values(const Mechanism& m, const ModelVariant& v) {
  std::vector<double> values;
  for (const MechanismParameter& p : m.parameters(v)) values.push_back(p.typical);
  return values;
}

void check_range(const std::string& mechanism, const MechanismParameter& p, double value) {
  if (value >= p.lo && value <= p.hi) return;
  std::ostringstream msg;
  msg << "mechanism '" << mechanism << "': " << p.name << " = " << value << " is outside [" << p.lo << ", " << p.hi
      << "]";
  throw ConfigError(msg.str());
}

namespace {

void apply_one(ModelVariant& v, const std::string& name, const nlohmann::json& settings, const std::string& where) {
  const std::string at = where + "." + name;
  const Mechanism* m = nullptr;
  try {
    m = &find_mechanism(name);
  } catch (const ConfigError& e) {
    throw ConfigError(at + ": " + e.what());
  }
  if (!settings.is_object()) throw ConfigError(at + ": expected an object of parameters");
  const std::vector<MechanismParameter> params = m->parameters(v);
  std::vector<double> values;
  for (const MechanismParameter& p : params)
    values.push_back(settings.contains(p.name) ? parse_parameter(settings.at(p.name), p.dimension, at + "." + p.name)
                                               : p.typical);
  for (const auto& [key, value] : settings.items()) {
    const bool known = std::any_of(params.begin(), params.end(), [&](const auto& p) { return p.name == key; });
    if (!known && key.rfind('_', 0) != 0) {
      std::string names;
      for (const auto& p : params) names += (names.empty() ? "" : ", ") + p.name;
      throw ConfigError(at + "." + key + ": unknown parameter (known: " + names + ")");
    }
  }
  try {
    m->apply(v, values);
  } catch (const ConfigError& e) {
    throw ConfigError(at + ": " + e.what());
  }
}

}  // namespace

void apply_mechanisms(ModelVariant& v, const nlohmann::json& block, const std::string& where) {
  if (!block.is_object()) throw ConfigError(where + ": expected an object of mechanisms");
  // JSON objects have no order, and one mechanism may need another (creep acts on yielding
  // contacts): apply in passes whatever applies, until all are on or none of the rest applies.
  std::vector<std::string> pending;
  for (const auto& [name, settings] : block.items()) pending.push_back(name);
  while (!pending.empty()) {
    const auto before = pending.size();
    std::erase_if(pending, [&](const std::string& name) {
      const Mechanism* m = nullptr;
      try {
        m = &find_mechanism(name);
      } catch (const ConfigError&) {
        return false;  // reported below, with its path
      }
      if (!m->applicable(v)) return false;
      apply_one(v, name, block.at(name), where);
      return true;
    });
    if (pending.size() == before) {
      apply_one(v, pending.front(), block.at(pending.front()), where);  // throws, naming why
      pending.erase(pending.begin());
    }
  }
}

}  // namespace ballast::dem
