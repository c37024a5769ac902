#pragma once
// Reading a number from a law's (or a modifier's) options block, with a message naming the key.
#include <string>

#include <nlohmann/json.hpp>

#include "ballast/config.h"

namespace ballast::dem {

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
