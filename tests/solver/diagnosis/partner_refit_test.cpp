// The finding refitted together with its partners (partner_refit.h). The "recordings" are the
// diagnosis's own specimens, simulated with half the model's Young's modulus and seen through a
// frame of 2e-7 m/N. Frame compliance is the finding, and its partner is the Young's modulus (a
// modulus fitted without the frame's spring is too soft by it). In compression the two trade off
// almost exactly (a softer rock and a softer frame both soften every branch), so the partner
// must not be kept: measured, the compliance alone leaves a chi-square of 1.19 over 6 features and
// the joint refit 0.056 (E 40 GPa, compliance 2.26e-7), which falls short of the ln 6 = 1.79 the
// partner's parameter costs. On the tiny box of analysis/diagnosis/tiny-profile.json.
#include <cmath>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/diagnose.h"
#include "tiny_study.h"

namespace ballast::analysis::diagnosis {
namespace {

constexpr double kCompliance = 2e-7;  // m/N


class DiagnosisPartners : public TinyDiagnosis {
 protected:
  void SetUp() override {
    dem::ModelVariant truth = base_;
    truth.ballast.young = base_.ballast.young / 2;
    truth.frame_compliance = kCompliance;
    recordings_ = runner_.run_all(truth, {{TestKind::compression, 0, 1}, {TestKind::compression, 0, 2}});
    settings_.seeds = {1, 2};
    settings_.mechanisms = {"frame_compliance"};
  }
  std::vector<Recording> recordings_;
};

TEST_F(DiagnosisPartners, APartnerTheDataCannotTellFromTheMainParameterIsNotKept) {
  settings_.refit_partners = true;
  const Diagnosis d = diagnose(runner_, base_, recordings_, settings_);
  ASSERT_TRUE(d.refit.has_value()) << d.ranking.reason;
  ASSERT_EQ(d.refit->mechanism, "frame_compliance");
  ASSERT_TRUE(d.partners.has_value());
  const PartnerRefit& p = *d.partners;
  ASSERT_EQ(p.names, std::vector<std::string>{"young"});
  EXPECT_DOUBLE_EQ(p.before[0], base_.ballast.young);
  EXPECT_DOUBLE_EQ(p.main_before, d.refit->values.front());
  EXPECT_DOUBLE_EQ(p.chi2_main, d.refit->chi2_after);
  // The descent found a lower chi-square, but not by the partner's price.
  EXPECT_LT(p.chi2_joint, p.chi2_main) << p.sentence();
  EXPECT_GT(p.chi2_joint + std::log(static_cast<double>(d.residuals.size())), p.chi2_main) << p.sentence();
  EXPECT_FALSE(p.kept) << p.sentence();
  EXPECT_NE(p.after[0], p.before[0]) << "the report gives what the joint refit found";
  // The fitted model is the main refit's.
  EXPECT_EQ(d.fitted.ballast.young, base_.ballast.young);
  EXPECT_EQ(d.fitted.frame_compliance, d.refit->values.front());
  EXPECT_NE(d.markdown().find("not kept"), std::string::npos);
  EXPECT_FALSE(d.to_json().at("partners").at("kept").get<bool>());
}

TEST_F(DiagnosisPartners, OffByDefault) {
  ASSERT_FALSE(settings_.refit_partners);
  const Diagnosis d = diagnose(runner_, base_, recordings_, settings_);
  ASSERT_TRUE(d.refit.has_value()) << d.ranking.reason;
  EXPECT_FALSE(d.partners.has_value());
  EXPECT_EQ(d.fitted.ballast.young, base_.ballast.young);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
