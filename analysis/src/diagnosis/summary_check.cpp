#include "ballast/analysis/diagnosis/summary_check.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <numeric>
#include <sstream>

#include "ballast/analysis/error.h"
#include "ballast/analysis/recording_analysis.h"

namespace ballast::analysis::diagnosis {
namespace {

using Repeats = std::map<std::string, std::vector<double>>;

// B per compression test, and phi and psi per shear test from the features, which take them over
// the study's metric window as the paper does. A test whose branches never cross B's window (its
// specimen gave way) has no B.
Repeats summary_metrics(const std::vector<Recording>& recordings, const FeatureSettings& s) {
  Repeats out;
  for (std::size_t k = 0; k < recordings.size(); ++k) {
    if (recordings[k].meta.test_kind != TestKind::compression) continue;
    const ForcePathSeries series = force_path_of(recordings[k], "recording " + std::to_string(k + 1));
    try {
      out["B"].push_back(compression_metrics(series.force, series.path, s.compression).stiffness);
    } catch (const AnalysisError&) {
    }
  }
  for (const auto& [key, values] : feature_table(recordings, s)) {
    const std::size_t dot = key.rfind('.');
    if (key.rfind("shear.", 0) != 0 || dot == 5) continue;
    const std::string feature = key.substr(dot + 1), load = key.substr(6, dot - 6);
    const std::string at = " at " + load.substr(0, load.size() - 2) + " kN";
    if (feature == "dilation_angle") out["psi" + at] = values;
    if (feature == "friction_angle") out["phi" + at] = values;
  }
  return out;
}

}  // namespace

bool SummaryCheck::hidden() const {
  return !metrics.empty() && std::all_of(metrics.begin(), metrics.end(), [](const SummaryMetric& m) { return m.inside(); });
}

std::string SummaryCheck::words() const {
  if (metrics.empty()) return "not compared: neither side has B, psi or phi of the other's tests";
  std::ostringstream w;
  w << std::setprecision(3);
  if (hidden()) {
    w << "hidden from B, psi and phi (every mean inside the unplanted repeats' range)";
    return w.str();
  }
  w << "visible to the summary checks:";
  const char* sep = " ";
  for (const SummaryMetric& m : metrics) {
    if (m.inside()) continue;
    w << sep << m.key << " " << m.planted_mean * m.to_unit << " " << m.unit << " outside " << m.unplanted_min * m.to_unit
      << "-" << m.unplanted_max * m.to_unit;
    sep = "; ";
  }
  return w.str();
}

nlohmann::json SummaryCheck::to_json() const {
  nlohmann::json j = {{"hidden", hidden()}, {"metrics", nlohmann::json::array()}};
  for (const SummaryMetric& m : metrics)
    j["metrics"].push_back({{"metric", m.key},
                            {"planted_mean", m.planted_mean},
                            {"unplanted_min", m.unplanted_min},
                            {"unplanted_max", m.unplanted_max},
                            {"inside", m.inside()}});
  return j;
}

SummaryCheck summary_check(const std::vector<Recording>& planted, const std::vector<Recording>& unplanted,
                           const FeatureSettings& settings) {
  const Repeats with = summary_metrics(planted, settings), without = summary_metrics(unplanted, settings);
  const double deg = 180.0 / 3.14159265358979323846;
  SummaryCheck out;
  auto add = [&](const std::string& key, const std::vector<double>& p, const std::vector<double>& u) {
    SummaryMetric m{key, std::accumulate(p.begin(), p.end(), 0.0) / static_cast<double>(p.size()),
                    *std::min_element(u.begin(), u.end()), *std::max_element(u.begin(), u.end()), "deg", deg};
    if (key == "B") {
      m.unit = "kN/mm";
      m.to_unit = 1e-6;
    }
    out.metrics.push_back(m);
  };
  // Key order: "B" sorts before the angles, then phi and psi by load.
  for (const auto& [key, p] : with) {
    const auto u = without.find(key);
    if (u == without.end() || p.empty() || u->second.empty()) continue;
    add(key, p, u->second);
  }
  return out;
}

}  // namespace ballast::analysis::diagnosis
