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

}  // namespace
}  // namespace ballast::analysis::diagnosis
