#include "ballast/dem/law_registry.h"

#include <map>
#include <stdexcept>

namespace ballast::dem {
namespace {

// A function-local static, so registration from other files' static initialisers finds it built.
std::map<std::string, ForceLoopFactory>& laws() {
  static std::map<std::string, ForceLoopFactory> table;
  return table;
}

std::map<std::string, ForceLoopModifier>& modifiers() {
  static std::map<std::string, ForceLoopModifier> table;
  return table;
}

template <class Table>
std::vector<std::string> keys(const Table& table) {
  std::vector<std::string> names;
  for (const auto& [name, value] : table) names.push_back(name);
  return names;
}

}  // namespace

bool register_law(const std::string& name, ForceLoopFactory make) {
  if (!laws().emplace(name, make).second)
    throw std::logic_error("contact law '" + name + "' is registered twice");
  return true;
}

bool register_law_modifier(const std::string& key, ForceLoopModifier wrap) {
  if (!modifiers().emplace(key, wrap).second)
    throw std::logic_error("law modifier '" + key + "' is registered twice");
  return true;
}

std::unique_ptr<ForceLoop> make_force_loop(const std::string& name, const nlohmann::json& params,
                                           const std::string& where) {
  nlohmann::json law_params = params;
  std::vector<std::pair<std::string, ForceLoopModifier>> wraps;
  if (params.is_object())
    for (const auto& [key, wrap] : modifiers())
      if (params.contains(key)) {
        wraps.emplace_back(key, wrap);
        law_params.erase(key);
      }
  const auto it = laws().find(name);
  if (it == laws().end()) {
    std::string known;
    for (const auto& n : registered_laws()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError(where + ": unknown contact law '" + name + "' (known: " + known + ")");
  }
  std::unique_ptr<ForceLoop> loop = it->second(law_params, where);
  for (const auto& [key, wrap] : wraps) loop = wrap(std::move(loop), params.at(key), where + "." + key);
  return loop;
}

std::vector<std::string> registered_laws() { return keys(laws()); }
std::vector<std::string> registered_law_modifiers() { return keys(modifiers()); }

}  // namespace ballast::dem
