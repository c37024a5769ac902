// The held-out judgement (held_out.h) on hand-made chi-squares: the criterion is the ranking's BIC,
// chi2 + k ln N, and a finding needs a gain of `evidence` (6) over the unchanged model's chi2 there.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/held_out.h"
#include "ballast/analysis/error.h"

namespace ballast::analysis::diagnosis {
namespace {

TEST(DiagnosisHeldOut, TheBestOnTheHeldOutSeedsIsConfirmedWhenItBeatsTheUnchangedModelThere) {
  // 10 features: the criterion adds ln 10 = 2.30 to each chi2; 40 - 12.30 = 27.7 >= 6.
  const HeldOut h = judge_held_out({5, 6}, 40, 10, {{"a", 1, 20, 0}, {"b", 1, 10, 0}});
  ASSERT_EQ(h.candidates.size(), 2u);
  EXPECT_EQ(h.candidates.front().mechanism, "b");
  EXPECT_NEAR(h.candidates.front().criterion, 10 + std::log(10.0), 1e-12);
  EXPECT_TRUE(h.confirmed) << h.reason;
  EXPECT_NE(h.reason.find("(5 6)"), std::string::npos) << h.reason;
}

TEST(DiagnosisHeldOut, AGainBelowTheEvidenceIsNotAFinding) {
  // 10 - (6 + 2.30) = 1.70: better than the unchanged model, but not by 6.
  const HeldOut h = judge_held_out({5}, 10, 10, {{"a", 1, 6, 0}});
  EXPECT_FALSE(h.confirmed);
  EXPECT_NE(h.reason.find("does not beat"), std::string::npos) << h.reason;
  // The same with the evidence lowered to 1.5 is one.
  EXPECT_TRUE(judge_held_out({5}, 10, 10, {{"a", 1, 6, 0}}, {3.0, 1.5}).confirmed);
}

TEST(DiagnosisHeldOut, ACandidateWhoseRunsStoppedSortsLastAndNothingAtAllIsNoFinding) {
  const double stopped = std::numeric_limits<double>::infinity();
  const HeldOut h = judge_held_out({5}, 100, 4, {{"stops", 1, stopped, 0}, {"fits", 1, 1, 0}});
  EXPECT_EQ(h.candidates.front().mechanism, "fits");
  EXPECT_TRUE(h.confirmed);
  EXPECT_FALSE(judge_held_out({5}, 100, 4, {{"stops", 1, stopped, 0}}).confirmed);
  EXPECT_FALSE(judge_held_out({5}, 100, 4, {}).confirmed);
  EXPECT_THROW(judge_held_out({5}, 100, 0, {}), AnalysisError);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
