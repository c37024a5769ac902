#pragma once
// Reading a number from a law's (or a modifier's) options block, with a message naming the key.
#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/config.h"

namespace ballast::dem {

// Throws ConfigError naming `where` unless j is an object whose keys are among `known` ("law", the
// law's own name key, and keys starting with '_', comments, are always allowed).
inline void check_options(const nlohmann::json& j, const std::string& owner, const std::vector<std::string>& known,
                          const std::string& where) {
  if (!j.is_object()) throw ConfigError(where + ": expected an object for the '" + owner + "' options");
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  for (const auto& [key, value] : j.items())
    if (key != "law" && key.rfind('_', 0) != 0 && std::find(known.begin(), known.end(), key) == known.end())
      throw ConfigError(where + "." + key + ": unknown option of '" + owner + "' (known: " + list + ")");
}

// j[key] as a number in [lo, hi]; throws ConfigError naming where.key otherwise.
inline double option_in(const nlohmann::json& j, const std::string& key, const std::string& where, double lo,
                        double hi) {
  const auto& v = j.at(key);
  if (!v.is_number()) throw ConfigError(where + "." + key + ": expected a number, got " + v.dump());
  const double x = v.get<double>();
  if (!(x >= lo && x <= hi))
    throw ConfigError(where + "." + key + ": " + std::to_string(x) + " is outside [" + std::to_string(lo) +
                      ", " + std::to_string(hi) + "]");
  return x;
}

}  // namespace ballast::dem
