#pragma once
// The starting model fitted to the recordings' compression slope before anything is diagnosed (issue
// 11, item 7: "starting from HM fitted to the compression slope"), as the paper parametrised its
// Hertz-Mindlin set "to fit to the compression test" (Sect. 4). A model parameter
// (dem::find_model_parameter: the Young's modulus) moves along its logarithm until the simulations'
// mean B (the paper's slope over the study's window, compression_metrics.h) lies within the
// standard error of the difference (the recordings' and the simulations' at the start) of theirs: monotone_root.h on log(B_sim / B_rec), the first step from
// B ~ E^(2/3) (a Hertzian contact's stiffness at a given force), the next ones from the secant.
// Where the root lies beyond the parameter's range, the fit ends at the bound and says so: a small
// box's loose packing can be softer than the recordings at any modulus a rock may have.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/analysis/diagnosis/features.h"
#include "ballast/analysis/diagnosis/monotone_root.h"
#include "ballast/analysis/diagnosis/variant_runner.h"

namespace ballast::analysis::diagnosis {

struct StartFit {
  std::string parameter;
  double before = 0, after = 0;                      // SI
  double measured = 0, standard_error = 0;           // N/m: the recordings' mean B and its standard error
  double simulated_standard_error = 0;               // N/m: of the simulations' mean B at the start
  double tolerance = 0;                              // N/m: the two standard errors combined: the fit's aim
  double simulated_before = 0, simulated_after = 0;  // N/m: the simulations' mean B
  int evaluations = 0;
  bool converged = false, at_bound = false;

  nlohmann::json to_json() const;
  std::string sentence() const;  // for the report
};

struct StartFitResult {
  StartFit fit;
  dem::ModelVariant variant;  // the base at the fitted value
};

// The B values, one per compression recording (the analysis's B over `features`' window).
std::vector<double> compression_slopes(const std::vector<Recording>& recordings, const FeatureSettings& features);

// `floor_fraction`: the recordings' standard deviation is floored at this fraction of their mean, as
// in the residuals (ResidualSettings), and so is the simulations'. Throws ConfigError for an
// unknown parameter, AnalysisError for fewer than two compression recordings or seeds.
StartFitResult fit_start(VariantRunner& runner, const dem::ModelVariant& base, const std::vector<Recording>& recordings,
                         const std::vector<std::uint64_t>& seeds, const std::string& parameter, double floor_fraction,
                         int max_evaluations = 6);

}  // namespace ballast::analysis::diagnosis
