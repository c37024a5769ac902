#include "ballast/analysis/diagnosis/features.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ballast/analysis/error.h"
#include "ballast/analysis/line_fit.h"
#include "ballast/analysis/loading_cycles.h"
#include "ballast/analysis/recording_analysis.h"
#include "ballast/analysis/statistics.h"

namespace ballast::analysis::diagnosis {
namespace {

// Samples [begin, end) with force inside [lo, hi] of one branch, as a group for the common slope.
SampleGroup window_group(std::span<const double> force, std::span<const double> path, std::size_t begin,
                         std::size_t end, double lo, double hi) {
  SampleGroup g;
  for (std::size_t k = begin; k < end; ++k)
    if (force[k] >= lo && force[k] <= hi) {
      g.x.push_back(path[k]);
      g.y.push_back(force[k]);
    }
  return g;
}

double slope_over(std::vector<SampleGroup> groups, const std::string& what, const std::string& name) {
  std::erase_if(groups, [](const SampleGroup& g) { return g.x.size() < 2; });
  if (groups.empty()) throw AnalysisError(name + ": no branch has two samples for the " + what);
  return common_slope(groups);
}

std::string load_key(double newtons) {
  std::ostringstream s;
  s << std::round(newtons / 100.0) / 10.0 << "kN";
  return s.str();
}

}  // namespace

FeatureSettings feature_settings(const Study& study) {
  const std::vector<double>& levels = study.compression.levels;
  if (levels.size() < 4) throw AnalysisError(study.file.string() + ": /compression/levels: need at least four levels");
  FeatureSettings s;
  s.compression.force_lo = levels[1];
  s.compression.force_hi = levels[3];
  s.compression.settlement_force = 0.5 * (levels[1] + levels[2]);
  s.shear_path_end = study.shear.path;
  s.shear = {study.shear.path / 2, study.shear.path * 5 / 6};
  return s;
}

std::map<std::string, double> compression_features(const Recording& r, const FeatureSettings& s,
                                                   const std::string& name) {
  const ForcePathSeries series = force_path_of(r, name);
  const std::span<const double> force = series.force, path = series.path;
  const CompressionMetrics m = compression_metrics(force, path, s.compression);
  const double top = *std::max_element(force.begin(), force.end());
  std::map<std::string, double> f;
  f["initial_path"] = m.initial_path;
  std::vector<SampleGroup> low, high, unloading;
  std::vector<double> creep;
  for (std::size_t c = 0; c < m.cycles.size(); ++c) {
    const LoadingCycle& cycle = m.cycles[c];
    if (c > 0) {  // the first branch is the virgin one, whose path the initial_path feature covers
      low.push_back(window_group(force, path, cycle.trough, cycle.peak + 1, 0.2 * top, 0.5 * top));
      high.push_back(window_group(force, path, cycle.trough, cycle.peak + 1, 0.6 * top, 0.95 * top));
    }
    const std::size_t next = c + 1 < m.cycles.size() ? m.cycles[c + 1].trough : force.size();
    unloading.push_back(window_group(force, path, cycle.peak, next, 0.3 * top, 0.9 * top));
    const double peak = force[cycle.peak];
    std::size_t hold_start = cycle.peak;
    while (hold_start > cycle.trough && force[hold_start - 1] >= 0.98 * peak) --hold_start;
    std::size_t hold_end = cycle.peak;
    while (hold_end + 1 < next && force[hold_end + 1] >= 0.98 * peak) ++hold_end;
    creep.push_back(path[hold_end] - path[hold_start]);
  }
  f["loading_slope_low"] = slope_over(low, "reloading slope at 20-50 % of the top force", name);
  f["loading_slope_high"] = slope_over(high, "reloading slope at 60-95 % of the top force", name);
  f["unloading_slope"] = slope_over(unloading, "unloading slope at 30-90 % of the top force", name);
  f["hold_creep"] = median(creep);
  if (!m.settlements.empty()) f["settlement"] = median(m.settlements);
  return f;
}

std::map<std::string, double> shear_features(const Recording& r, const FeatureSettings& s, const std::string& name) {
  const std::vector<double>& shear_path = r.values(channel::shear_path);
  const std::vector<double>& shear_force = r.values(channel::shear_force);
  const std::vector<double> dilation = dilation_of(r.values(channel::vertical_path));
  const double s0 = shear_path.front();
  std::vector<double> x, q;
  for (std::size_t k = 0; k < shear_path.size(); ++k)
    if (shear_path[k] - s0 <= 0.1 * s.shear_path_end) {
      x.push_back(shear_path[k] - s0);
      q.push_back(shear_force[k]);
    }
  std::map<std::string, double> f;
  if (x.size() < 2) throw AnalysisError(name + ": fewer than two samples in the first tenth of the shear path");
  f["initial_shear_slope"] = fit_line(x, q).slope;
  const auto lowest = std::min_element(dilation.begin(), dilation.end());
  f["initial_contraction"] = -*lowest;
  f["dilation_onset"] = shear_path[static_cast<std::size_t>(lowest - dilation.begin())] - s0;
  if (shear_path.back() - s0 >= s.shear.hi) {
    f["friction_angle"] = secant_friction_angle(shear_path, shear_force, normal_load_of(r, name), s.shear);
    f["dilation_angle"] = dilation_angle(shear_path, dilation, s.shear);
  }
  return f;
}

FeatureTable feature_table(const std::vector<Recording>& recordings, const FeatureSettings& s) {
  FeatureTable table;
  std::map<std::string, std::map<double, std::vector<double>>> by_load;  // feature -> load -> repeats
  for (std::size_t k = 0; k < recordings.size(); ++k) {
    const Recording& r = recordings[k];
    const std::string name = "recording " + std::to_string(k + 1) + " (" + r.meta.ballast + ", " +
                             to_string(r.meta.test_kind) + ", repeat " + std::to_string(r.meta.repeat) + ")";
    if (r.meta.test_kind == TestKind::compression) {
      for (const auto& [key, value] : compression_features(r, s, name)) table["compression." + key].push_back(value);
    } else {
      const double load = normal_load_of(r, name);
      for (const auto& [key, value] : shear_features(r, s, name)) {
        table["shear." + load_key(load) + "." + key].push_back(value);
        by_load[key][load].push_back(value);
      }
    }
  }
  for (const char* key : {"friction_angle", "dilation_angle"}) {
    const auto found = by_load.find(key);
    if (found == by_load.end() || found->second.size() < 2) continue;
    const auto& loads = found->second;
    const auto& lo = loads.begin()->second;
    const auto& hi = loads.rbegin()->second;
    const double span = loads.rbegin()->first - loads.begin()->first;
    std::vector<double>& trend = table["shear." + std::string(key) + "_trend"];
    for (std::size_t k = 0; k < std::min(lo.size(), hi.size()); ++k) trend.push_back((hi[k] - lo[k]) / span);
  }
  return table;
}

FeatureDescription describe_feature(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  const std::string feature = key.substr(dot + 1);
  std::string load;
  if (key.rfind("shear.", 0) == 0 && dot > 6) load = key.substr(6, dot - 6);
  const std::string at = load.empty() ? "" : " at " + load.substr(0, load.size() - 2) + " kN";
  const double deg = 180.0 / 3.14159265358979323846;
  static const std::map<std::string, FeatureDescription> known = {
      {"initial_path", {"initial path (first loading)", "path", "mm", 1e3}},
      {"loading_slope_low", {"reloading branches at low force (20-50 % of the top load)", "slope", "kN/mm", 1e-6}},
      {"loading_slope_high", {"reloading branches at high force (60-95 % of the top load)", "slope", "kN/mm", 1e-6}},
      {"unloading_slope", {"unloading branches (30-90 % of the top load)", "slope", "kN/mm", 1e-6}},
      {"hold_creep", {"holds at the top load", "path gained while holding", "mm", 1e3}},
      {"settlement", {"settlement between cycles", "path increment", "mm", 1e3}},
      {"initial_shear_slope", {"start of shearing (first tenth of the path)", "shear force slope", "kN/mm", 1e-6}},
      {"friction_angle", {"mobilised shear force", "secant friction angle phi", "deg", deg}},
      {"initial_contraction", {"initial contraction in shear", "largest contraction", "mm", 1e3}},
      {"dilation_onset", {"dilation onset", "shear path at the largest contraction", "mm", 1e3}},
      {"dilation_angle", {"dilation", "dilation angle psi", "deg", deg}},
      {"friction_angle_trend", {"trend of phi with the normal load", "change of phi", "deg/kN", deg * 1e3}},
      {"dilation_angle_trend", {"trend of psi with the normal load", "change of psi", "deg/kN", deg * 1e3}},
  };
  const auto found = known.find(feature);
  if (found == known.end()) return {key, "value", "SI", 1.0};
  FeatureDescription d = found->second;
  d.phase += at;
  return d;
}

}  // namespace ballast::analysis::diagnosis
