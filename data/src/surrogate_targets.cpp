#include "ballast/data/surrogate_targets.h"

#include <cmath>
#include <fstream>
#include <numbers>

#include "ballast/data/error.h"
#include "ballast/data/units.h"

namespace ballast::data {

namespace {

double positive(const nlohmann::json& obj, const std::string& key, const std::string& where) {
  if (!obj.is_object() || !obj.contains(key) || !obj[key].is_number() || !(obj[key].get<double>() > 0))
    throw DataError(where + "/" + key + ": expected a positive number");
  return obj[key].get<double>();
}

// {"10 kN": degrees, ...} -> {newtons: radians}
std::map<double, double> angles_by_load(const nlohmann::json& obj, const std::string& where) {
  if (!obj.is_object() || obj.empty()) throw DataError(where + ": expected {\"10 kN\": degrees, ...}");
  std::map<double, double> out;
  for (const auto& [load, deg] : obj.items()) {
    const auto space = load.find(' ');
    const auto factor = space == std::string::npos ? std::nullopt : si_factor(load.substr(space + 1), Dimension::force);
    double value = 0;
    try {
      value = std::stod(load.substr(0, space));
    } catch (const std::exception&) {
      throw DataError(where + "/" + load + ": the key must be a force such as \"10 kN\"");
    }
    if (!factor) throw DataError(where + "/" + load + ": the key must be a force such as \"10 kN\"");
    if (!deg.is_number() || deg.get<double>() <= 0 || deg.get<double>() >= 90)
      throw DataError(where + "/" + load + ": expected an angle in degrees between 0 and 90");
    out[value * *factor] = deg.get<double>() * std::numbers::pi / 180.0;
  }
  return out;
}

}  // namespace

SurrogateTargets parse_targets(const nlohmann::json& doc, const std::string& where) {
  SurrogateTargets t;
  t.sample_interval = positive(doc, "sample_interval_s", where);
  t.compression_tests = int(positive(doc, "compression_tests", where));
  t.shear_repeats = int(positive(doc, "shear_repeats", where));
  if (!doc.contains("ballasts") || !doc["ballasts"].is_object() || doc["ballasts"].empty())
    throw DataError(where + "/ballasts: expected an object of ballast types");
  for (const auto& [name, b] : doc["ballasts"].items()) {
    const std::string here = where + "/ballasts/" + name;
    BallastTargets bt;
    bt.name = name;
    if (!b.contains("B_kN_per_mm")) throw DataError(here + "/B_kN_per_mm: missing");
    const auto& slope = b["B_kN_per_mm"];
    constexpr double kN_per_mm = 1e6;  // N/m
    bt.b_median = positive(slope, "median", here + "/B_kN_per_mm") * kN_per_mm;
    bt.b_min = positive(slope, "min", here + "/B_kN_per_mm") * kN_per_mm;
    bt.b_max = positive(slope, "max", here + "/B_kN_per_mm") * kN_per_mm;
    if (!(bt.b_min <= bt.b_median && bt.b_median <= bt.b_max))
      throw DataError(here + "/B_kN_per_mm: expected min <= median <= max");
    bt.settlement_per_cycle = positive(b, "settlement_mm_per_cycle", here) * 1e-3;
    bt.friction_angle = angles_by_load(b.value("friction_angle_deg", nlohmann::json()), here + "/friction_angle_deg");
    bt.dilation_angle = angles_by_load(b.value("dilation_angle_deg", nlohmann::json()), here + "/dilation_angle_deg");
    t.ballasts.push_back(std::move(bt));
  }
  return t;
}

SurrogateTargets load_targets(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw DataError(file.string() + ": cannot open");
  try {
    return parse_targets(nlohmann::json::parse(in), file.string() + ": ");
  } catch (const nlohmann::json::parse_error& e) {
    throw DataError(file.string() + ": not valid JSON: " + e.what());
  }
}

}  // namespace ballast::data
