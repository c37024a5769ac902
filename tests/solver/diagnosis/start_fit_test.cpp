// The starting model fitted to the recordings' compression slope (start_fit.h). The "recordings" are
// the Hertz-Mindlin set with twice its Young's modulus on the fit's own specimens; the fit starts
// from the set's 150 GPa, and the diagnosis then starts from the fitted model. On the tiny box of
// analysis/diagnosis/tiny-profile.json B is a chaotic function of E even on the same two
// specimens: measured (2026-12-18), 150 GPa 11.4 kN/mm, 300 GPa (the recordings) 19.5, 338 GPa
// 17.3, 431 GPa 17.2, 521 GPa 15.5, 672 GPa 9.4, 734 GPa 21.2. So this test asserts the fit's
// direction, budget and bookkeeping; the root finder's convergence is tested in closed form
// (monotone_root_test.cpp).
#include <cmath>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/diagnose.h"
#include "ballast/analysis/diagnosis/start_fit.h"
#include "ballast/analysis/error.h"
#include "ballast/config.h"
#include "tiny_study.h"

namespace ballast::analysis::diagnosis {
namespace {

TEST(DiagnosisStartFit, TheModulusIsFittedToTheRecordingsCompressionSlope) {
  const Study study = tiny_study();
  VariantRunner runner{study, "calcite_cdm", ""};
  const dem::ModelVariant hm = model_variant(study, "calcite_hm");
  dem::ModelVariant truth = hm;
  truth.ballast.young = 2 * hm.ballast.young;
  const std::vector<Recording> recordings =
      runner.run_all(truth, {{TestKind::compression, 0, 1}, {TestKind::compression, 0, 2}});
  // Through diagnose(), which then starts from the fitted model (one candidate, ranked only).
  DiagnosisSettings s;
  s.seeds = {1, 2};
  s.start_fit = "young";
  s.mechanisms = {"frame_compliance"};
  s.refit_enabled = false;
  const Diagnosis d = diagnose(runner, hm, recordings, s);
  ASSERT_TRUE(d.start_fit.has_value());
  const StartFit& f = *d.start_fit;
  EXPECT_DOUBLE_EQ(f.before, 150e9);
  EXPECT_DOUBLE_EQ(d.fitted.ballast.young, f.after);
  EXPECT_EQ(d.lead().rfind(f.sentence(), 0), 0u) << "what diagnose prints opens with the fit";
  EXPECT_NE(d.markdown().find(d.lead()), std::string::npos);
  EXPECT_DOUBLE_EQ(d.to_json().at("start_fit").at("after").get<double>(), f.after);
  EXPECT_GT(std::abs(f.simulated_before - f.measured), f.tolerance) << "the start must be off for the test to mean anything";
  // The slope was too soft, so the modulus goes up, inside its range, to the evaluated point whose
  // B is closest to the recordings'.
  EXPECT_GT(f.after, f.before) << f.sentence();
  EXPECT_LT(f.after, 1e12) << f.sentence();
  EXPECT_LT(std::abs(f.simulated_after - f.measured), std::abs(f.simulated_before - f.measured)) << f.sentence();
  EXPECT_GE(f.evaluations, 2);
  EXPECT_LE(f.evaluations, 6);
  EXPECT_DOUBLE_EQ(f.tolerance, std::hypot(f.standard_error, f.simulated_standard_error));
  EXPECT_GE(f.simulated_standard_error, 0.02 * f.measured / std::sqrt(2.0));  // the floor
  EXPECT_EQ(f.converged, std::abs(std::log(f.simulated_after / f.measured)) <= std::log1p(f.tolerance / f.measured));
  EXPECT_NE(f.sentence().find("young 1.5e+11 -> "), std::string::npos) << f.sentence();
}

TEST(DiagnosisStartFit, AnUnknownParameterIsRefusedBeforeAnyRun) {
  const Study study = tiny_study();
  VariantRunner runner{study, "calcite_cdm", ""};
  EXPECT_THROW(fit_start(runner, model_variant(study, "calcite_hm"), {}, {1, 2}, "youngs", 0.02), ConfigError);
  EXPECT_EQ(runner.simulations(), 0);
}

TEST(DiagnosisStartFit, OneSeedHasNoSpreadToJudgeBy) {
  const Study study = tiny_study();
  VariantRunner runner{study, "calcite_cdm", ""};
  EXPECT_THROW(fit_start(runner, model_variant(study, "calcite_hm"), {}, {1}, "young", 0.02), AnalysisError);
  EXPECT_EQ(runner.simulations(), 0);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
