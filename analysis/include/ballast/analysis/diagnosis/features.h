#pragma once
// Residual features: the phases of each test, reduced to one number each, so that a mismatch can be
// located ("the loading branches at high force", "the holds") instead of summed over a whole curve.
//
// Compression (per test; F_top = the largest force):
//   initial_path        [m]   first sample to 98 % of the first peak (analysis's definition)
//   loading_slope_low   [N/m] common slope of the reloading branches (all but the first) at 20-50 % F_top
//   loading_slope_high  [N/m] the same at 60-95 % F_top: with loading_slope_low, the branches' shape
//   unloading_slope     [N/m] common slope of the unloading branches at 30-90 % F_top
//   hold_creep          [m]   median over cycles of the path gained from 98 % of the peak to the peak's end
//   settlement          [m]   median path increment between cycles at the settlement force
//   plate_tilt          [rad] median over cycles of the plate's tilt in the top hold less that in
//                             the trough before it (where the recording has the channel)
// Shear (per test at one normal load; s = shear path, path_end its planned end):
//   initial_shear_slope [N/m] slope of shear force over s for s < path_end/10
//   friction_angle      [rad] phi, the secant friction angle over the metric window
//   initial_contraction [m]   the largest contraction before dilation
//   dilation_onset      [m]   s where the contraction is largest
//   dilation_angle      [rad] psi over the metric window
//   plate_tilt          [rad] the plate's tilt over the metric window less that over the first
//                             fiftieth of the path (where the recording has the channel)
// Trends with the normal load (from the per-load means): friction_angle_trend, dilation_angle_trend
// [rad/N], the change between the smallest and the largest load per newton.
#include <map>
#include <string>
#include <vector>

#include "ballast/analysis/compression_metrics.h"
#include "ballast/config.h"
#include "ballast/analysis/shear_metrics.h"
#include "ballast/recording.h"

namespace ballast::analysis::diagnosis {

struct FeatureSettings {
  CompressionSettings compression;  // B's window and the settlement force
  ShearWindow shear;                // psi's and phi's window
  double shear_path_end = 30e-3;    // m, the planned shear path
};

// The windows of the study's programme, as analyse --study derives them: B between the second and
// fourth level, settlement midway between the second and third, psi and phi over 1/2 to 5/6 of the
// planned shear path (for the paper exactly 15-25 kN, 17.5 kN, 15-25 mm).
FeatureSettings feature_settings(const Study& study);

// One value per feature name (see above) for one test; a slope no branch has two samples for is
// left out. Throws AnalysisError naming `name` where the test has no cycles or too short a path.
std::map<std::string, double> compression_features(const Recording& r, const FeatureSettings& s, const std::string& name);
std::map<std::string, double> shear_features(const Recording& r, const FeatureSettings& s, const std::string& name);

// The repeats of every feature, keyed "compression.<feature>" and "shear.<load in kN>kN.<feature>",
// plus the trends "shear.<feature>_trend" as single values per repeat index where every load has it.
using FeatureTable = std::map<std::string, std::vector<double>>;
FeatureTable feature_table(const std::vector<Recording>& recordings, const FeatureSettings& s);

// Whether a feature key needs the recording of a test of this kind (and, in shear, nominal load
// [N]): what a chi-square on some features must simulate. A trend needs every shear test.
bool feature_needs(const std::string& key, TestKind kind, double normal_load);

// Where a feature key belongs and how to say it: phase in words, unit and the factor to it.
struct FeatureDescription {
  std::string phase;   // e.g. "loading branches at high force (60-95 % of the top load)"
  std::string what;    // e.g. "slope"
  std::string unit;    // for display, e.g. "kN/mm"
  double to_unit = 1;  // SI value x to_unit = displayed value
};
FeatureDescription describe_feature(const std::string& key);

}  // namespace ballast::analysis::diagnosis
