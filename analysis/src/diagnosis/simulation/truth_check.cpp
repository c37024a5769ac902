#include "ballast/analysis/diagnosis/truth_check.h"

#include <limits>
#include <sstream>

namespace ballast::analysis::diagnosis {
namespace {

TruthOnSeeds on_seeds(VariantRunner& runner, const dem::ModelVariant& base, const dem::ModelVariant& truth,
                      const FeatureTable& measured, const std::vector<TestRequest>& tests,
                      const std::vector<std::uint64_t>& seeds, const DiagnosisSettings& settings) {
  const FeatureSettings features = feature_settings(runner.study());
  runner.prefetch({VariantRunner::jobs_of(base, tests, seeds), VariantRunner::jobs_of(truth, tests, seeds)});
  const std::vector<Residual> before =
      residuals(measured, feature_table(runner.run_all(base, tests, seeds), features), settings.residuals);
  std::optional<FeatureTable> truth_features;
  try {
    truth_features = feature_table(runner.run_all(truth, tests, seeds), features);
  } catch (const SimulationFailed&) {
    // the truth's own runs stopped: it earns nothing
  }
  return judge_truth(seeds, before, truth_features, settings.rank);
}

}  // namespace

TruthOnSeeds judge_truth(std::vector<std::uint64_t> seeds, const std::vector<Residual>& before,
                         const std::optional<FeatureTable>& truth, const RankSettings& settings) {
  TruthOnSeeds t;
  t.seeds = std::move(seeds);
  t.features = before.size();
  t.null_chi2 = chi_square(before);
  t.truth_chi2 = truth ? chi_square_with_weights_of(before, *truth) : std::numeric_limits<double>::infinity();
  t.gain = t.null_chi2 - criterion(t.truth_chi2, 1, t.features);
  t.beats_null = t.gain >= settings.evidence;
  return t;
}

TruthCheck check_truth(VariantRunner& runner, const dem::ModelVariant& base, const dem::ModelVariant& truth,
                       const std::vector<Recording>& recordings, const DiagnosisSettings& settings) {
  const std::vector<TestRequest> tests = tests_of(recordings);
  const FeatureTable measured = feature_table(recordings, feature_settings(runner.study()));
  TruthCheck c;
  c.refit_seeds = on_seeds(runner, base, truth, measured, tests, settings.seeds, settings);
  if (!settings.held_out_seeds.empty())
    c.held_out = on_seeds(runner, base, truth, measured, tests, settings.held_out_seeds, settings);
  return c;
}

nlohmann::json TruthOnSeeds::to_json() const {
  return {{"seeds", seeds},           {"features", features}, {"null_chi2", null_chi2},
          {"truth_chi2", truth_chi2}, {"gain", gain},         {"beats_null", beats_null}};
}

nlohmann::json TruthCheck::to_json() const {
  nlohmann::json j = {{"refit_seeds", refit_seeds.to_json()}, {"detectable", detectable()}};
  j["held_out"] = held_out ? held_out->to_json() : nlohmann::json(nullptr);
  return j;
}

std::string TruthCheck::words() const {
  std::ostringstream w;
  w.precision(3);
  const auto say = [&](const TruthOnSeeds& s, const char* where) {
    w << where << " the true model leaves a chi-square of " << s.truth_chi2 << " against the unchanged model's "
      << s.null_chi2 << " (gain " << s.gain << " on the criterion, " << (s.beats_null ? "enough" : "not enough")
      << ")";
  };
  say(refit_seeds, "On the refit's seeds");
  if (held_out) say(*held_out, "; on the held-out seeds");
  w << (detectable() ? ": the plant is detectable at this scale" : ": the plant is below what this box and these seeds detect");
  return w.str();
}

}  // namespace ballast::analysis::diagnosis
