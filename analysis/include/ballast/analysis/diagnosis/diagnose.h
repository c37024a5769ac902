#pragma once
// The diagnosis from end to end (issue 11): locate, attribute, refit.
//   0. on request, fit the base's modulus to the recordings' compression slope (start_fit.h);
//   1. simulate the base variant for every test the recordings hold (compression; shear at each
//      normal load), one run per seed, and compare features (residuals.h);
//   2. simulate each candidate mechanism switched on at its typical parameters on the same seeds
//      (common specimens, so the signature is the mechanism's and not the specimens'), and rank
//      (attribution.h);
//   3. if some feature lies outside the scatter, refit the main parameter of the ranking's first
//      candidates, on request further ones (refit_while_left): line_minimum.h along its
//      logarithm, first at 4^-2 ... 4^2 times the value the ranking's amplitude gives (which can
//      be far off: 5.6 times for creep, measured), stopping
//      when the bracket's chi-squares agree within the scatter (1) or it has narrowed to 10 % of
//      the parameter, and rank them again on the chi-square their refitted
//      simulations leave: a signature is linear in the mechanism's strength, its effect need not be
//      (measured on the tiny box: contact creep at 4 times its typical strength turned the unloading
//      slope negative, which its typical step did not show, and frame compliance ranked first on
//      the signatures alone);
//   4. on request, the refitted candidates simulated again on seeds the refit did not see
//      (held_out.h): the finding must hold there;
//   5. the finding's main parameter refitted again together with its partners (partner_refit.h),
//      kept where they earn their parameters (and hold on the held-out seeds);
//   6. the paper's Eq. 1 errors of the medians before and after (over the held-out seeds too, where
//      they were simulated).
// A candidate whose sensitivity runs stop (SimulationFailed: a sphere left the box, say) is reported
// as failed and left out of the ranking; in a refit, an evaluation that stops counts as the worst
// (an infinite chi-square), and a candidate whose every refit evaluation stops is dropped. Only the
// base variant's own runs stopping ends the diagnosis.
// The recordings' metadata are not read beyond test kind, ballast and normal load; the features'
// windows come from the runner's study (feature_settings).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/analysis/diagnosis/attribution.h"
#include "ballast/analysis/diagnosis/held_out.h"
#include "ballast/analysis/diagnosis/line_minimum.h"
#include "ballast/analysis/diagnosis/partner_refit.h"
#include "ballast/analysis/diagnosis/start_fit.h"
#include "ballast/analysis/diagnosis/variant_runner.h"

namespace ballast::analysis::diagnosis {

struct DiagnosisSettings {
  std::vector<std::uint64_t> seeds = {1, 2, 3};
  std::vector<std::string> mechanisms;  // candidates; empty: every registered one that applies
  // Sensitivity steps in place of the mechanisms' typical values, {"frame_compliance": {"compliance":
  // 1e-7}}: a numerical choice for a rig of another scale, not knowledge of the data.
  nlohmann::json steps = nlohmann::json::object();
  ResidualSettings residuals;
  RankSettings rank;
  // A chi-square of 1 (the scatter) or a tenth of the main parameter's logarithm (10 %).
  MinimiseSettings refit{1.0, 0.1, 12};
  bool refit_enabled = true;
  std::size_t refit_candidates = 2;  // refitted and ranked again at least (and the leader always)
  // Further candidates, in ranking order and those whose signature explained nothing among them,
  // are refitted while every refit so far leaves more than this share of the chi-square, up to
  // refit_max refits in all: a signature is linear in the strength, and an effect that its step
  // hardly shows (rolling resistance on the tiny box: 0.7 % explained at 0.1, phi 20 -> 65 deg at
  // 0.4) is otherwise never tried. Off (0) by default: each refit is a minimum over simulations
  // that chaos rerolls, so every further candidate is another chance to fit noise. In a null case
  // on denser specimens four refits ran (640 simulations) and the best left 21.1 of 35.9, a
  // finding by the criterion; that wants a check on seeds the refit did not see first.
  double refit_while_left = 0;
  std::size_t refit_max = 4;
  // The refit's objective sums over the features whose signature moves by at least this many
  // standard errors (attribution.h, moved_by; where the sensitivity step moves none that far, those
  // the candidate moves at the refit's first guess of its strength); 0: over every feature. The
  // others are rerolled by the specimens' chaos at each evaluation and add noise to the valley, not
  // information about the parameter. The refitted candidates are still ranked, and judged on
  // held-out seeds, on all.
  double refit_on_moved = 0;
  // Specimen seeds the refit does not see (held_out.h); empty: the finding is the in-sample one.
  std::vector<std::uint64_t> held_out_seeds;
  // The finding recalibrated together with its partners (partner_refit.h). Off by default, as the
  // blind benchmark is measured without it (it scores the main parameter); the workflow's
  // diagnosis of the paper's data switches it on, since there the Young's modulus of the
  // Hertz-Mindlin fit must follow contact yielding.
  bool refit_partners = false;
  // Once held-out seeds confirm a finding (and no partners were kept), its main parameter is
  // refitted on the refit's and the held-out seeds together, from the refit's value: the fitted
  // model's. Its chi-squares on all of those seeds are not comparable with the refit's.
  bool final_on_every_seed = true;
  DescentSettings partners;
  // A model parameter ("young") fitted to the recordings' compression slope before the diagnosis
  // (start_fit.h), on the refit's seeds; empty: the model is diagnosed as given.
  std::string start_fit;
};

// The tests the recordings hold: compression, and shear at each normal load (seed 0).
std::vector<TestRequest> tests_of(const std::vector<Recording>& recordings);

// The paper's Eq. 1 between the medians of recordings and simulations.
struct CurveErrors {
  std::optional<double> compression_path;             // eps_rel(p_exp, p_sim)
  std::map<double, double> dilation, shear_force;     // per normal load [N]
  double total() const;                               // sum of all of them
  nlohmann::json to_json() const;
};

struct Refit {
  std::string mechanism;
  std::vector<std::string> names;
  std::vector<double> values;  // SI, in the mechanism's parameter order
  std::vector<std::uint64_t> seeds;  // the specimens it was fitted on
  double chi2_before = 0, chi2_after = 0;
  int evaluations = 0;
  int stopped_evaluations = 0;  // of those, evaluations whose simulations stopped (counted as worst)
  bool converged = false;
  // The main parameter's values evaluated (SI, increasing) and their chi-squares (infinite where
  // the simulations stopped): the valley the refit saw.
  std::vector<std::pair<double, double>> samples;
  // The features the samples' chi-square sums over (DiagnosisSettings::refit_on_moved); empty: all,
  // and then the samples' minimum is chi2_after.
  std::vector<std::string> objective;
  // Whether those are the features the candidate moves at the refit's start rather than at its
  // sensitivity step (which moved none by refit_on_moved standard errors).
  bool objective_at_start = false;
};

// A candidate left out of the ranking because its simulations stopped.
struct FailedCandidate {
  std::string mechanism;
  std::string stage;  // "sensitivity" (at its step) or "refit" (every evaluation stopped)
  std::string error;  // SimulationFailed's message: the test, the seed and why
};

struct Diagnosis {
  std::optional<StartFit> start_fit;  // where settings.start_fit names a parameter; the rest starts from it
  std::vector<Residual> residuals;
  Ranking ranking;
  std::vector<FailedCandidate> failed;
  std::string words;
  CurveErrors errors_before;
  // The specimens errors_before and errors_after are medians over: the refit's seeds, and the
  // held-out ones too where they were simulated and the finding refitted.
  std::vector<std::uint64_t> eq1_seeds;
  std::optional<Refit> refit;       // of the finding
  std::vector<Refit> alternatives;  // the other candidates refitted (all of them where no finding)
  std::optional<HeldOut> held_out;  // where held_out_seeds were given and the ranking had a finding
  std::optional<PartnerRefit> partners;  // of the finding, where it names partners; `fitted` has them if kept
  std::optional<Refit> on_every_seed;    // of the finding (settings.final_on_every_seed); `fitted` has it
  std::vector<Residual> residuals_after;
  std::optional<CurveErrors> errors_after;
  dem::ModelVariant fitted;  // the base, with the refitted mechanism switched on if any
  int simulations = 0, cache_hits = 0;

  nlohmann::json to_json() const;
  std::string lead() const;      // the start fit's sentence, if any, then `words`: what a reader sees first
  std::string markdown() const;  // a report section
};

Diagnosis diagnose(VariantRunner& runner, const dem::ModelVariant& base, const std::vector<Recording>& recordings,
                   const DiagnosisSettings& settings);

// Eq. 1 of the medians (time-shifted for compression, on the shear-path grid for shear).
CurveErrors curve_errors(const std::vector<Recording>& measured, const std::vector<Recording>& simulated);

}  // namespace ballast::analysis::diagnosis
