#include "ballast/analysis/diagnosis/features.h"

#include <algorithm>
#include <cmath>
#include <optional>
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

// Nothing where no branch has two samples in the window: a specimen that gave way during a
// branch (a 40-clump box under Hertz-Mindlin dropped from 397 N to zero) leaves that feature out
// for that test rather than ending the diagnosis.
std::optional<double> slope_over(std::vector<SampleGroup> groups) {
  std::erase_if(groups, [](const SampleGroup& g) { return g.x.size() < 2; });
  if (groups.empty()) return std::nullopt;
  return common_slope(groups);
}

double median_over(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  return median(std::span<const double>(v).subspan(begin, end - begin));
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
  std::vector<double> creep, tilt_gained;
  const std::vector<double>* tilt = r.has(channel::plate_tilt) ? &r.values(channel::plate_tilt) : nullptr;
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
    if (tilt) {
      // Medians of the angle over the top hold and over the trough before it: the sensors' noise
      // lifts both alike, so their difference has none of the bias a noisy angle's size has.
      std::size_t trough_end = cycle.trough;
      while (trough_end + 1 < cycle.peak && force[trough_end + 1] <= force[cycle.trough] + 0.02 * top) ++trough_end;
      std::size_t trough_start = cycle.trough;
      while (trough_start > 0 && force[trough_start - 1] <= force[cycle.trough] + 0.02 * top) --trough_start;
      tilt_gained.push_back(median_over(*tilt, hold_start, hold_end + 1) - median_over(*tilt, trough_start, trough_end + 1));
    }
  }
  for (const auto& [key, groups] : {std::pair{"loading_slope_low", &low}, {"loading_slope_high", &high},
                                    {"unloading_slope", &unloading}})
    if (const std::optional<double> slope = slope_over(*groups)) f[key] = *slope;
  f["hold_creep"] = median(creep);
  if (!m.settlements.empty()) f["settlement"] = median(m.settlements);
  if (!tilt_gained.empty()) f["plate_tilt"] = median(tilt_gained);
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
    if (r.has(channel::plate_tilt)) {
      // Median over the metric window less the median over the first fiftieth of the path, as in
      // compression: free of the noise's bias.
      std::size_t start_end = 0, window_begin = 0, window_end = 0;
      for (std::size_t k = 0; k < shear_path.size(); ++k) {
        const double at = shear_path[k] - s0;
        if (at <= 0.02 * s.shear_path_end) start_end = k + 1;
        if (at < s.shear.lo) window_begin = k + 1;
        if (at <= s.shear.hi) window_end = k + 1;
      }
      const std::vector<double>& tilt = r.values(channel::plate_tilt);
      if (start_end > 0 && window_end > window_begin)
        f["plate_tilt"] = median_over(tilt, window_begin, window_end) - median_over(tilt, 0, start_end);
    }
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

bool feature_needs(const std::string& key, TestKind kind, double normal_load) {
  if (kind == TestKind::compression) return key.rfind("compression.", 0) == 0;
  if (key.rfind("shear.", 0) != 0) return false;
  const std::string rest = key.substr(6);
  if (rest.find('.') == std::string::npos) return true;  // a trend over the loads
  return rest.rfind(load_key(normal_load) + ".", 0) == 0;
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
      {"plate_tilt", {"tilt of the loading plate", "angle gained under load", "mrad", 1e3}},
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
