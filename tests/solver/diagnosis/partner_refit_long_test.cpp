// The finding refitted together with its partners (partner_refit.h), the paper's story at the tiny
// box's scale: recordings of the CDM set (E 60 GPa, sigma_max 600 MPa, beta 0.0154) on the
// diagnosis's own specimens, diagnosed from the Hertz-Mindlin set (E 150 GPa). Contact yielding is
// the finding, and with it the modulus must come down. Compression only, two seeds; about 50
// evaluations of two CDM runs each, so it carries the "long" label (scripts/test --long).
#include <cmath>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/diagnose.h"
#include "tiny_study.h"

namespace ballast::analysis::diagnosis {
namespace {

TEST(DiagnosisPartnersHmToCdm, ContactYieldingIsRefittedTogetherWithTheModulusAndBeta) {
  const Study study = tiny_study();
  VariantRunner runner{study, "calcite_cdm", ""};
  const dem::ModelVariant cdm = model_variant(study, "calcite_cdm"), hm = model_variant(study, "calcite_hm");
  const std::vector<Recording> recordings =
      runner.run_all(cdm, {{TestKind::compression, 0, 1}, {TestKind::compression, 0, 2}});
  DiagnosisSettings s;
  s.seeds = {1, 2};
  s.mechanisms = {"contact_yielding"};
  s.refit_partners = true;
  const Diagnosis d = diagnose(runner, hm, recordings, s);
  ASSERT_TRUE(d.refit.has_value()) << d.ranking.reason;
  ASSERT_TRUE(d.partners.has_value());
  const PartnerRefit& p = *d.partners;
  ASSERT_EQ(p.names, (std::vector<std::string>{"beta", "young"}));  // after[1] below is the modulus
  // Measured (2026-12-18): sigma_max 1.88 GPa alone, chi-square 8.5 over 6 features; jointly beta
  // 0.01 -> 0.0296, E 150 -> 135 GPa, sigma_max 1.82 GPa, chi-square 3.34 in 33 evaluations. The
  // 40-clump box's compression pins the modulus only weakly: the truth's 60 GPa is not reached.
  EXPECT_TRUE(p.kept) << p.sentence();
  EXPECT_LT(p.chi2_joint + 2 * std::log(static_cast<double>(d.residuals.size())), p.chi2_main) << p.sentence();
  EXPECT_LT(p.after[1], p.before[1]) << "the modulus must come down from the Hertz-Mindlin set's: " << p.sentence();
  EXPECT_DOUBLE_EQ(d.fitted.ballast.young, p.after[1]);
  EXPECT_EQ(d.fitted.law, "cdm");
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
