// The scorer's check of the planted truth (truth_check.h) on hand-made residuals: the expected
// numbers are the BIC of attribution.h worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "ballast/analysis/diagnosis/truth_check.h"

namespace ballast::analysis::diagnosis {
namespace {

// Three features, the unchanged model off by t = 4, 1 and -2 standard errors: chi-square 21.
std::vector<Residual> unchanged() {
  return {{"a", 10.0, 6.0, 1.0, 1.0, 4.0, 4.0}, {"b", 5.0, 4.5, 1.0, 0.5, 0.5, 1.0}, {"c", 0.0, 4.0, 2.0, 2.0, -2.0, -2.0}};
}

TEST(DiagnosisTruthCheck, ATruthThatMatchesTheRecordingsGainsTheNullChiSquareLessOneParameter) {
  const FeatureTable truth = {{"a", {9.0, 11.0}}, {"b", {5.0, 5.0}}, {"c", {-1.0, 1.0}}};  // the recordings' means
  const TruthOnSeeds t = judge_truth({5, 6}, unchanged(), truth, RankSettings{});
  EXPECT_DOUBLE_EQ(t.null_chi2, 21.0);
  EXPECT_DOUBLE_EQ(t.truth_chi2, 0.0);
  EXPECT_NEAR(t.gain, 21.0 - std::log(3.0), 1e-12);  // BIC: one parameter, three features
  EXPECT_TRUE(t.beats_null);
  EXPECT_EQ(t.features, 3u);
}

TEST(DiagnosisTruthCheck, ATruthNoBetterThanTheUnchangedModelIsBelowDetection) {
  // Half of each difference removed: chi-square 21/4, a gain of 15.75 - ln 3 = 14.65, short of 16.
  const FeatureTable truth = {{"a", {8.0}}, {"b", {4.75}}, {"c", {2.0}}};
  RankSettings strict;
  strict.evidence = 16;
  const TruthOnSeeds t = judge_truth({1}, unchanged(), truth, strict);
  EXPECT_NEAR(t.truth_chi2, 21.0 / 4, 1e-12);
  EXPECT_NEAR(t.gain, 21.0 - 21.0 / 4 - std::log(3.0), 1e-12);
  EXPECT_FALSE(t.beats_null);
}

TEST(DiagnosisTruthCheck, ATruthWhoseRunsStoppedEarnsNothing) {
  const TruthOnSeeds t = judge_truth({1}, unchanged(), std::nullopt, RankSettings{});
  EXPECT_TRUE(std::isinf(t.truth_chi2));
  EXPECT_FALSE(t.beats_null);
}

TEST(DiagnosisTruthCheck, DetectableOnlyWhereTheTruthAlsoHoldsOnTheHeldOutSeeds) {
  const FeatureTable exact = {{"a", {10.0}}, {"b", {5.0}}, {"c", {0.0}}};
  TruthCheck c;
  c.refit_seeds = judge_truth({1, 2}, unchanged(), exact, RankSettings{});
  EXPECT_TRUE(c.detectable());  // no seeds held out: the refit's seeds decide
  c.held_out = judge_truth({3, 4}, unchanged(), FeatureTable{{"a", {6.0}}, {"b", {4.5}}, {"c", {4.0}}}, RankSettings{});
  EXPECT_FALSE(c.held_out->beats_null);  // the unchanged model's own features: gain -ln 3
  EXPECT_FALSE(c.detectable());
  EXPECT_NE(c.words().find("below what this box and these seeds detect"), std::string::npos);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
