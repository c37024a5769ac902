#pragma once
// The finding recalibrated together with what it trades off against (issue 11: "calibrate its
// parameters together with those it interacts with"). After its main parameter's refit, the
// mechanism's partners (dem::Mechanism::partners: its own further parameters, and model parameters
// such as the ballast's Young's modulus), then the main parameter again, are minimised in turn
// along their logarithms (coordinate_descent.h: a first look at half and twice each value), from
// where the main refit ended, on the main refit's objective. The joint values are kept only where
// the partners earn their parameters: the chi-square falls by more than ln N for each (BIC, as the
// ranking charges parameters); with held-out seeds, diagnose() also asks the joint variant to beat
// the main refit on them by more than the scatter.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/analysis/diagnosis/coordinate_descent.h"
#include "ballast/analysis/diagnosis/features.h"
#include "ballast/analysis/diagnosis/residuals.h"
#include "ballast/analysis/diagnosis/variant_runner.h"

namespace ballast::analysis::diagnosis {

struct PartnerRefit {
  std::string mechanism;
  std::vector<std::string> names;     // the partners refitted, in Mechanism::partners() order
  std::vector<double> before, after;  // SI: in the main refit, and refitted with it
  std::string main_name;
  double main_before = 0, main_after = 0;
  double chi2_main = 0, chi2_joint = 0;  // on the refit's seeds
  std::optional<double> held_out_main, held_out_joint;
  int evaluations = 0, sweeps = 0;
  bool kept = false;
  std::string reason;

  nlohmann::json to_json() const;
  std::string sentence() const;  // for the report
};

struct JointFit {
  PartnerRefit refit;
  dem::ModelVariant variant;  // the base with the mechanism on at the joint values, kept or not
};

// `values`: the mechanism's values (SI, parameters() order) where the main refit ended, with
// chi-square `chi2_main`; `before`: the base's residuals, whose standard errors weigh the objective.
// Nothing where the mechanism names no partner (or none has a positive value to start from).
std::optional<JointFit> refit_partners(VariantRunner& runner, const dem::ModelVariant& base, const dem::Mechanism& m,
                                       std::span<const double> values, double chi2_main,
                                       const std::vector<Residual>& before, const std::vector<TestRequest>& tests,
                                       const std::vector<std::uint64_t>& seeds, const FeatureSettings& features,
                                       const DescentSettings& settings = {});

}  // namespace ballast::analysis::diagnosis
