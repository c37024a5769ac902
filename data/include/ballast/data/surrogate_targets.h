#pragma once
// The published numbers a surrogate set is built to reproduce (data/surrogate-targets.json).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ballast::data {

struct BallastTargets {
  std::string name;
  double b_median = 0, b_min = 0, b_max = 0;  // N/m, loading slope between 15 and 25 kN
  double settlement_per_cycle = 0;             // m
  std::map<double, double> friction_angle;     // normal load [N] -> secant friction angle [rad]
  std::map<double, double> dilation_angle;     // normal load [N] -> dilation angle [rad]
};

struct SurrogateTargets {
  double sample_interval = 0;  // s
  int compression_tests = 0;
  int shear_repeats = 0;
  std::vector<BallastTargets> ballasts;
};

// Throws DataError naming the file and JSON path for a missing or malformed value.
SurrogateTargets parse_targets(const nlohmann::json& doc, const std::string& where);
SurrogateTargets load_targets(const std::filesystem::path& file);

}  // namespace ballast::data
