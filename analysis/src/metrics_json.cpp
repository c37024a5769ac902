#include "ballast/analysis/metrics_json.h"



#include "ballast/analysis/statistics.h"

namespace ballast::analysis {
namespace {

constexpr double kn_per_mm = 1e6;  // N/m
constexpr double mm = 1e-3;        // m
constexpr double kn = 1e3;         // N

nlohmann::json in_mm(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const double x : v) out.push_back(x / mm);
  return out;
}

}  // namespace

nlohmann::json to_json(const CompressionMetrics& m) {
  nlohmann::json branches = nlohmann::json::array();
  for (const auto& b : m.branch_stiffness) branches.push_back(b ? nlohmann::json(*b / kn_per_mm) : nlohmann::json());
  nlohmann::json cycles = nlohmann::json::array();
  for (const LoadingCycle& c : m.cycles) cycles.push_back({{"trough_sample", c.trough}, {"peak_sample", c.peak}});
  return {{"B_kN_per_mm", m.stiffness / kn_per_mm},
          {"branch_B_kN_per_mm", branches},
          {"settlement_points_mm", in_mm(m.settlement_points)},
          {"settlements_mm", in_mm(m.settlements)},
          {"settlement_median_mm", m.settlements.empty() ? nlohmann::json() : nlohmann::json(median(m.settlements) / mm)},
          {"initial_path_mm", m.initial_path / mm},
          {"loading_cycles", cycles}};
}

nlohmann::json to_json(const CompressionSettings& s) {
  return {{"B_window_kN", {s.force_lo / kn, s.force_hi / kn}},
          {"settlement_force_kN", s.settlement_force / kn},
          {"initial_peak_fraction", s.initial_peak_fraction},
          {"cycle_thresholds", {{"low_fraction", s.cycles.low_fraction}, {"high_fraction", s.cycles.high_fraction}}}};
}

nlohmann::json to_json(const TimeShiftOptions& o) {
  return {{"search", to_string(o.method.search)},
          {"radius", o.method.radius},
          {"local_cost", o.method.dtw.cost == LocalCost::absolute ? "absolute" : "squared"},
          {"step_pattern", o.method.dtw.step == StepPattern::symmetric1 ? "symmetric1" : "symmetric2"},
          {"run_value", to_string(o.run_value)},
          {"zero_paths", o.zero_paths}};
}

nlohmann::json to_json(const ShearWindow& w) { return {{"window_mm", {w.lo / mm, w.hi / mm}}}; }

nlohmann::json to_json(const CompressionComparison& c) {
  return {{"eps_rel_vertical_path", c.path_error}, {"force_dtw_distance_N", c.dtw_distance}};
}

nlohmann::json to_json(const ShearComparison& c) {
  return {{"eps_rel_dilation", c.dilation_error},
          {"eps_rel_shear_force", c.shear_force_error},
          {"x_end_mm", c.x_end / mm},
          {"samples", c.samples}};
}

}  // namespace ballast::analysis
