#include <cmath>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/attribution.h"
#include "ballast/analysis/diagnosis/in_words.h"

namespace ballast::analysis::diagnosis {
namespace {

std::vector<Residual> with_t(const std::vector<double>& t) {
  std::vector<Residual> r;
  for (std::size_t i = 0; i < t.size(); ++i) {
    Residual x;
    x.key = "compression.loading_slope_high";
    x.t = t[i];
    x.in_scatter = t[i];
    x.standard_error = 1;
    r.push_back(x);
  }
  return r;
}

TEST(DiagnosisAttribution, PlantedSignatureRanksFirstWithItsAmplitude) {
  const std::vector<double> a = {1, 2, 0, 0, 1}, b = {0, 0, 1, 1, 0};
  std::vector<double> t;
  for (double x : a) t.push_back(2 * x);
  t[2] = 0.1;  // a little of something else
  const Ranking r = rank(with_t(t), {{"b", 1, b}, {"a", 1, a}});
  ASSERT_TRUE(r.finding) << r.reason;
  EXPECT_EQ(r.candidates.front().mechanism, "a");
  // t = 2a + 0.1 e3, a orthogonal to e3: amplitude 2 exactly, 0.01 of chi2 left.
  EXPECT_NEAR(r.candidates.front().amplitude, 2.0, 1e-12);
  EXPECT_NEAR(r.candidates.front().chi2, 0.01, 1e-12);
  EXPECT_NEAR(r.candidates.front().criterion, 0.01 + std::log(5.0), 1e-12);  // BIC: k ln N
  EXPECT_NE(in_words(with_t(t), r).find("Best explanation: a"), std::string::npos);
}

TEST(DiagnosisAttribution, ExtraParametersArePenalised) {
  // Both explain everything; the one with two parameters loses by ln N.
  const std::vector<double> a = {3, 3, 3, 3};
  const Ranking r = rank(with_t(a), {{"two", 2, a}, {"one", 1, a}});
  EXPECT_EQ(r.candidates.front().mechanism, "one");
  EXPECT_NEAR(r.candidates[1].criterion - r.candidates[0].criterion, std::log(4.0), 1e-12);
}

TEST(DiagnosisAttribution, NoFindingInsideTheScatterOrAgainstTheSignature) {
  const std::vector<double> a = {1, 1, 1, 1};
  EXPECT_FALSE(rank(with_t({2.9, -1, 0.5, 1}), {{"a", 1, a}}).finding);
  // Far outside the scatter, but opposite to the only signature: amplitude clipped at zero.
  const Ranking r = rank(with_t({-5, -5, -5, -5}), {{"a", 1, a}});
  EXPECT_FALSE(r.finding);
  EXPECT_DOUBLE_EQ(r.candidates.front().amplitude, 0.0);
}

TEST(DiagnosisAttribution, ARefittedChiSquareReordersTheCandidatesAndDecidesTheFinding) {
  // t = 4 x (1, 1, 1, 1): "a" has the shape (chi-square 0), "b" half of it (32 left), so on
  // signatures a ranks first; the null's chi-square is 64.
  const std::vector<Residual> res = with_t({4, 4, 4, 4});
  Ranking r = rank(res, {{"a", 1, {1, 1, 1, 1}}, {"b", 1, {1, 1, 0, 0}}});
  ASSERT_EQ(r.candidates.front().mechanism, "a");
  ASSERT_TRUE(r.finding);
  // a's refitted simulations leave 20: still first (b: 32 on its signature).
  take_refitted(r, 0, 20, res);
  EXPECT_EQ(r.candidates.front().mechanism, "a");
  EXPECT_NEAR(r.candidates.front().criterion, 20 + std::log(4.0), 1e-12);
  EXPECT_NEAR(r.candidates.front().explained, 1 - 20.0 / 64, 1e-12);
  // b's leave 0.5: b first, a finding by 64 - (0.5 + ln 4).
  take_refitted(r, 1, 0.5, res);
  EXPECT_EQ(r.candidates.front().mechanism, "b");
  EXPECT_TRUE(r.candidates.front().refitted);
  EXPECT_TRUE(r.finding) << r.reason;
  // Refits that leave nearly the null's chi-square are no finding.
  take_refitted(r, 0, 62, res);  // b
  EXPECT_EQ(r.candidates.front().mechanism, "a");
  EXPECT_TRUE(r.finding);
  take_refitted(r, 0, 62, res);  // a
  EXPECT_FALSE(r.finding) << r.reason;
}

TEST(DiagnosisAttribution, TheRefitsObjectiveKeepsTheFeaturesItsSignatureMoves) {
  std::vector<Residual> res = with_t({5, 1, -4, 0.5});
  const char* keys[] = {"f0", "f1", "f2", "f3"};
  for (std::size_t i = 0; i < res.size(); ++i) res[i].key = keys[i];
  // |change| >= 3 on f0 (3 exactly: the bound is inclusive) and f2 (-7); f1 and f3 move less,
  // whatever their residual.
  const std::vector<Residual> moved = moved_by(res, {"a", 1, {3, 2.9, -7, 0}}, 3);
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_EQ(moved[0].key, "f0");
  EXPECT_EQ(moved[1].key, "f2");
  EXPECT_DOUBLE_EQ(moved[1].t, -4);
  // A signature that moves nothing that far leaves the objective on every feature.
  EXPECT_EQ(moved_by(res, {"b", 1, {1, -1, 2, 0}}, 3).size(), 4u);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
