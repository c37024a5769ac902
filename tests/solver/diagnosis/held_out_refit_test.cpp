// A refit's finding must hold on specimens it did not see (DiagnosisSettings::held_out_seeds). On
// the tiny box, compression only, with frame compliance the one candidate (its deflection is added
// to the base run after the run, so refitting it costs no simulation).
//   - Planted: the "recordings" are the diagnosis's own specimens seen through a frame of 1e-6 m/N;
//     on held-out specimens the refitted frame still explains the softening.
//   - Not planted: the recordings are the held-out specimens' own runs, so whatever the refit's
//     seeds make of their differences from them, the unchanged model has a chi-square of exactly 0
//     on the held-out seeds, and nothing can beat it there. Those differences are inside the
//     scatter (largest |t| 1.6, measured), so the thresholds are lowered until the refit's seeds
//     call them a finding.
#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "ballast/analysis/diagnosis/diagnose.h"
#include "tiny_study.h"

namespace ballast::analysis::diagnosis {
namespace {

class DiagnosisHeldOutSeeds : public TinyDiagnosis {
 protected:
  void SetUp() override {
    settings_.seeds = {1, 2};
    settings_.held_out_seeds = {3, 4};
    settings_.mechanisms = {"frame_compliance"};
    settings_.steps = {{"frame_compliance", {{"compliance", 1e-7}}}};
  }
  std::vector<Recording> recordings_on(std::vector<std::uint64_t> seeds, double compliance) {
    dem::ModelVariant v = base_;
    v.frame_compliance = compliance;
    return runner_.run_all(v, {{TestKind::compression, 0, 0}}, seeds);
  }
};

TEST_F(DiagnosisHeldOutSeeds, APlantedComplianceIsConfirmedOnSpecimensTheRefitDidNotSee) {
  const Diagnosis d = diagnose(runner_, base_, recordings_on({1, 2}, 1e-6), settings_);
  ASSERT_TRUE(d.held_out.has_value()) << d.ranking.reason;
  EXPECT_TRUE(d.held_out->confirmed) << d.held_out->reason;
  EXPECT_TRUE(d.ranking.finding) << d.ranking.reason;
  ASSERT_TRUE(d.refit.has_value());
  EXPECT_NEAR(d.refit->values.front(), 1e-6, 0.25e-6);  // the 25 %
  // The held-out seeds' own specimens differ from the recordings' by more than the frame: the
  // refitted chi-square is not 0 there, but most of it is gone (measured 2026-12-18: 3.10 against
  // the unchanged model's 18.1, 0.17 of it; the bound asks for "most", not for the measured share, which
  // a compiler's different rounding can move through the specimens' chaos).
  ASSERT_EQ(d.held_out->candidates.size(), 1u);
  EXPECT_LT(d.held_out->candidates.front().chi2, 0.5 * d.held_out->null_chi2);
  EXPECT_NE(d.markdown().find("Held out: on seeds the refit did not see (3 4)"), std::string::npos) << d.markdown();
  // Confirmed, the compliance is refitted on all four seeds, and that is the fitted model's. The
  // recordings are seeds 1 and 2 seen through the frame, so seeds 3 and 4 pull it by their
  // specimens' difference; it stays within the 25 %.
  ASSERT_TRUE(d.on_every_seed.has_value());
  EXPECT_EQ(d.on_every_seed->seeds, (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_NEAR(d.on_every_seed->values.front(), 1e-6, 0.25e-6);
  EXPECT_DOUBLE_EQ(d.fitted.frame_compliance, d.on_every_seed->values.front());
  EXPECT_NE(d.markdown().find("then refitted on every seed: frame_compliance on seeds 1 2 3 4"), std::string::npos)
      << d.markdown();
  // Eq. 1, before and after, is of the medians over all four seeds (the same runs, so to the bit).
  const std::vector<std::uint64_t> every_seed = {1, 2, 3, 4};
  EXPECT_EQ(d.eq1_seeds, every_seed);
  const std::vector<TestRequest> compression = {{TestKind::compression, 0, 0}};
  const std::vector<Recording> recordings = recordings_on({1, 2}, 1e-6);
  EXPECT_EQ(d.errors_before.compression_path,
            curve_errors(recordings, runner_.run_all(base_, compression, every_seed)).compression_path);
  ASSERT_TRUE(d.errors_after.has_value());
  EXPECT_EQ(d.errors_after->compression_path,
            curve_errors(recordings, runner_.run_all(d.fitted, compression, every_seed)).compression_path);
  EXPECT_NE(d.markdown().find("| Eq. 1 error, medians over seeds 1 2 3 4 |"), std::string::npos) << d.markdown();
}

TEST_F(DiagnosisHeldOutSeeds, WithoutTheFinalRefitTheFittedModelIsTheRefits) {
  settings_.final_on_every_seed = false;
  const Diagnosis d = diagnose(runner_, base_, recordings_on({1, 2}, 1e-6), settings_);
  ASSERT_TRUE(d.refit.has_value()) << d.ranking.reason;
  EXPECT_FALSE(d.on_every_seed.has_value());
  EXPECT_DOUBLE_EQ(d.fitted.frame_compliance, d.refit->values.front());
}

TEST_F(DiagnosisHeldOutSeeds, WhatTheRefitMadeOfOtherSpecimensIsNotAFinding) {
  settings_.rank = {1.0, 0.5};
  const Diagnosis d = diagnose(runner_, base_, recordings_on({3, 4}, 0), settings_);
  // The premise: on seeds 1 and 2 the specimens differ from 3 and 4 enough for a finding there.
  ASSERT_TRUE(d.held_out.has_value()) << "no in-sample finding to refute: " << d.ranking.reason;
  EXPECT_EQ(d.held_out->null_chi2, 0.0);
  EXPECT_FALSE(d.held_out->confirmed);
  EXPECT_FALSE(d.ranking.finding) << d.ranking.reason;
  EXPECT_FALSE(d.refit.has_value());
  EXPECT_EQ(d.fitted, base_);
  EXPECT_EQ(d.eq1_seeds, settings_.seeds);  // nothing refitted is compared on the held-out seeds
  ASSERT_EQ(d.alternatives.size(), 1u);  // what was refitted is still reported
  EXPECT_EQ(d.alternatives.front().mechanism, "frame_compliance");
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
