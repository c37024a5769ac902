// Forward runs that the specimen's physics stops (dem::TestStopped) must not end a diagnosis: the
// runner caches them as failures beside the batch's good runs, and the diagnosis leaves a candidate
// whose runs stop out of the ranking, counting a refit evaluation that stops as the worst. (A
// CDM-fit diagnosis of the surrogate Calcite recordings on the tiny box ended after 62 simulations
// with "sphere 5 left the box" before this.) The candidates here are test doubles registered in this
// binary only; each stops by collapsing the ballast: at a Young's modulus of 1 Pa the spheres'
// weight pushes them through the floor in the first steps. On the tiny box of
// analysis/diagnosis/tiny-profile.json, compression only.
#include <unistd.h>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "tiny_study.h"
#include "ballast/analysis/diagnosis/diagnose.h"

namespace ballast::analysis::diagnosis {
namespace {

void collapse(dem::ModelVariant& v) {
  v.ballast.young = 1.0;
  if (v.ballast.sigma_max) v.ballast.sigma_max = v.ballast.young / 100;  // the CDM needs it below E*
}

// A frame compliance (no simulation of its own: the runner adds the deflection to the base run)
// whose variant collapses where `stops(value)`. Its second parameter does nothing and is never
// fitted, so the criterion must not charge for it.
class CollapsingCompliance : public dem::Mechanism {
 public:
  std::vector<dem::MechanismParameter> parameters(const dem::ModelVariant&) const override {
    return {{"compliance", "compliance", kStep, 1e-12, 1e-3}, {"unused", "dimensionless", 1, 0, 2}};
  }
  std::string description() const override { return "a test double"; }
  void apply(dem::ModelVariant& v, std::span<const double> values) const override {
    v.frame_compliance = values[0];
    if (stops(values[0])) collapse(v);
  }
  static constexpr double kStep = 1e-7;  // m/N

 private:
  virtual bool stops(double value) const = 0;
};

class AlwaysCollapses final : public CollapsingCompliance {
  std::string name() const override { return "always_collapses"; }
  bool stops(double) const override { return true; }
};

// Stops above 1.5 times the planted 1e-6 m/N: the refit's scan, which doubles up from about there,
// runs into it.
class CollapsesWhenStrong final : public CollapsingCompliance {
 public:
  static constexpr double kLimit = 15 * kStep;

 private:
  std::string name() const override { return "collapses_when_strong"; }
  bool stops(double value) const override { return value > kLimit; }
};

// Runs only at its step: the signature exists, every refit evaluation stops.
class RunsOnlyAtItsStep final : public CollapsingCompliance {
  std::string name() const override { return "runs_only_at_its_step"; }
  bool stops(double value) const override { return value != kStep; }
};

BALLAST_REGISTER_MECHANISM(AlwaysCollapses);
BALLAST_REGISTER_MECHANISM(CollapsesWhenStrong);
BALLAST_REGISTER_MECHANISM(RunsOnlyAtItsStep);

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("ballast-" + name + "-" + std::to_string(getpid()));
}

std::size_t files_starting(const std::filesystem::path& dir, const std::string& prefix) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().filename().string().starts_with(prefix);
  return n;
}

TEST(DiagnosisVariantRunner, AStoppedRunFailsTheBatchAndFailsAgainFromTheCache) {
  const Study study = tiny_study();
  const dem::ModelVariant base = model_variant(study, "calcite_cdm");
  dem::ModelVariant collapsed = base;
  collapse(collapsed);
  const std::filesystem::path cache = scratch("stopped-runs-cache");
  const TestRequest seed1{TestKind::compression, 0, 1}, seed2{TestKind::compression, 0, 2};
  {
    VariantRunner runner(study, "calcite_cdm", cache);
    runner.run(base, seed1);
    try {
      runner.run_all({{collapsed, seed1, &study}, {base, seed1, &study}, {base, seed2, &study}});
      ADD_FAILURE() << "a batch with a collapsed specimen came back whole";
    } catch (const SimulationFailed& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("compression, seed 1: test stopped"), std::string::npos) << what;
    }
    // The collapse stops within a second of simulated time; seed 2's run, a few seconds of wall
    // time, was abandoned or never started, and is not cached.
    EXPECT_EQ(runner.simulations(), 2);
    EXPECT_EQ(runner.cache_hits(), 1);
    EXPECT_EQ(files_starting(cache, "run-"), 1u);
    EXPECT_EQ(files_starting(cache, "stopped-"), 1u);
  }
  VariantRunner again(study, "calcite_cdm", cache);
  EXPECT_FALSE(again.run(base, seed1).values(channel::normal_force).empty());
  try {
    again.run(collapsed, seed1);
    ADD_FAILURE() << "the collapsed run came back from the cache";
  } catch (const SimulationFailed& e) {
    EXPECT_NE(std::string(e.what()).find("left the box"), std::string::npos) << e.what();
  }
  EXPECT_EQ(again.simulations(), 0);
  EXPECT_EQ(again.cache_hits(), 2);
  std::filesystem::remove_all(cache);
}

TEST(DiagnosisVariantRunner, APrefetchAbandonsOnlyTheBatchOfAStoppedRunAndLeavesItsFailureForRunAll) {
  const Study study = tiny_study();
  const dem::ModelVariant base = model_variant(study, "calcite_cdm");
  dem::ModelVariant collapsed = base;
  collapse(collapsed);
  const TestRequest seed1{TestKind::compression, 0, 1}, seed2{TestKind::compression, 0, 2};
  VariantRunner runner(study, "calcite_cdm", "");
  runner.prefetch({{{collapsed, seed1, nullptr}, {collapsed, seed2, nullptr}}, {{base, seed1, nullptr}, {base, seed2, nullptr}}});
  // The collapsed batch stopped (its second run abandoned or never started, as run_all's batch
  // above); the other batch ran whole, and what follows reads it, or the failure, from memory.
  EXPECT_GE(runner.simulations(), 3);  // a stop counts as a simulation, an abandoned run does not
  EXPECT_LE(runner.simulations(), 4);
  const int ran = runner.simulations();
  const std::vector<Recording> good = runner.run_all(base, {seed1, seed2});
  EXPECT_EQ(good.size(), 2u);
  EXPECT_FALSE(good[1].values(channel::normal_force).empty());
  EXPECT_EQ(runner.simulations(), ran);
  // A batch with a failure known fails before it runs anything, seed 2's run included.
  EXPECT_THROW(runner.run_all(collapsed, {seed2, seed1}), SimulationFailed);
  EXPECT_EQ(runner.simulations(), ran);
}

const FailedCandidate* failure_of(const Diagnosis& d, const std::string& mechanism) {
  for (const FailedCandidate& f : d.failed)
    if (f.mechanism == mechanism) return &f;
  return nullptr;
}

TEST(DiagnosisStoppedRuns, CandidatesWhoseRunsStopAreReportedAndLeftOutOfTheRanking) {
  const Study study = tiny_study();
  const dem::ModelVariant base = model_variant(study, "calcite_cdm");
  VariantRunner runner(study, "calcite_cdm", "");
  // "Recordings": the same specimens seen through a frame of 1e-6 m/N (1 mm/kN), ten times the step.
  dem::ModelVariant planted = base;
  planted.frame_compliance = 1e-6;
  const std::vector<Recording> recordings =
      runner.run_all(planted, {{TestKind::compression, 0, 1}, {TestKind::compression, 0, 2}});
  DiagnosisSettings s;
  s.seeds = {1, 2};
  s.mechanisms = {"always_collapses", "collapses_when_strong", "runs_only_at_its_step"};
  const Diagnosis d = diagnose(runner, base, recordings, s);

  const FailedCandidate* always = failure_of(d, "always_collapses");
  ASSERT_NE(always, nullptr);
  EXPECT_EQ(always->stage, "sensitivity");
  // Both of its runs collapse, side by side; the first to stop abandons the other, so which seed the
  // message names is a matter of timing (seed 2 in a clean-clone run of the suite at -j2).
  EXPECT_TRUE(always->error.find("seed 1: test stopped") != std::string::npos ||
              always->error.find("seed 2: test stopped") != std::string::npos)
      << always->error;
  const FailedCandidate* only_at_step = failure_of(d, "runs_only_at_its_step");
  ASSERT_NE(only_at_step, nullptr);
  EXPECT_EQ(only_at_step->stage, "refit");
  EXPECT_EQ(failure_of(d, "collapses_when_strong"), nullptr);
  ASSERT_EQ(d.ranking.candidates.size(), 1u);
  EXPECT_EQ(d.ranking.candidates.front().mechanism, "collapses_when_strong");
  EXPECT_EQ(d.ranking.candidates.front().parameters, 1u);  // only the compliance is fitted

  // Its refit met the collapse, counted it as worst and ended at a value that runs.
  ASSERT_TRUE(d.refit.has_value()) << d.ranking.reason;
  EXPECT_EQ(d.refit->mechanism, "collapses_when_strong");
  EXPECT_GT(d.refit->stopped_evaluations, 0);
  EXPECT_LT(d.refit->stopped_evaluations, d.refit->evaluations);
  EXPECT_TRUE(std::isfinite(d.refit->chi2_after));
  EXPECT_LT(d.refit->chi2_after, d.refit->chi2_before);
  EXPECT_LE(d.refit->values.front(), CollapsesWhenStrong::kLimit);

  const nlohmann::json j = d.to_json();
  ASSERT_EQ(j.at("failed").size(), 2u);
  EXPECT_EQ(j.at("refit").at("stopped_evaluations").get<int>(), d.refit->stopped_evaluations);
  // The samples say where: a stopped evaluation is null in the JSON, and only those beyond the limit stopped.
  const nlohmann::json& samples = j.at("refit").at("samples");
  ASSERT_EQ(samples.size(), static_cast<std::size_t>(d.refit->evaluations));
  int stopped = 0;
  for (const nlohmann::json& sample : samples) {
    const bool beyond = sample.at(0).get<double>() > CollapsesWhenStrong::kLimit;
    EXPECT_EQ(sample.at(1).is_null(), beyond) << sample;
    stopped += beyond;
  }
  EXPECT_EQ(stopped, d.refit->stopped_evaluations);
  const std::string md = d.markdown();
  EXPECT_NE(md.find("Left out of the ranking"), std::string::npos) << md;
  EXPECT_NE(md.find("always_collapses (sensitivity)"), std::string::npos) << md;
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
