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

}  // namespace

bool register_law(const std::string& name, ForceLoopFactory make) {
  if (!laws().emplace(name, make).second)
    throw std::logic_error("contact law '" + name + "' is registered twice");
  return true;
}

std::unique_ptr<ForceLoop> make_force_loop(const std::string& name, const nlohmann::json& params,
                                           const std::string& where) {
  const auto it = laws().find(name);
  if (it == laws().end()) {
    std::string known;
    for (const auto& n : registered_laws()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError(where + ": unknown contact law '" + name + "' (known: " + known + ")");
  }
  return it->second(params, where);
}

std::vector<std::string> registered_laws() {
  std::vector<std::string> names;
  for (const auto& [name, make] : laws()) names.push_back(name);
  return names;
}

}  // namespace ballast::dem
