#include <cmath>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/residuals.h"

namespace ballast::analysis::diagnosis {
namespace {

TEST(DiagnosisResiduals, ScatterUnitsAndStandardErrorByHand) {
  // measured {1, 2, 3}: mean 2, sd 1; simulated {4, 5}: mean 4.5, sd sqrt(0.5).
  const auto r = residuals({{"a", {1, 2, 3}}}, {{"a", {4, 5}}});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_DOUBLE_EQ(r[0].in_scatter, -2.5);
  EXPECT_NEAR(r[0].t, -2.5 / std::sqrt(1.0 / 3.0 + 0.5 / 2.0), 1e-12);
}

TEST(DiagnosisResiduals, ScatterIsFlooredAndSingleRepeatsAreSkipped) {
  // Identical repeats: the sd is floored at 2 % of the measured mean (100 -> 2).
  const auto r = residuals({{"a", {100, 100}}, {"b", {1}}}, {{"a", {104, 104}}, {"b", {1, 2}}});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_DOUBLE_EQ(r[0].in_scatter, -2.0);
  EXPECT_NEAR(r[0].t, -4.0 / std::sqrt(4.0 / 2 + 4.0 / 2), 1e-12);
  EXPECT_NEAR(chi_square(r), 4.0, 1e-12);
}

TEST(DiagnosisResiduals, ARefitsChiSquareKeepsTheReferencesWeights) {
  // Reference: measured {1, 2, 3} against simulated {4, 5}: standard error sqrt(1/3 + 1/4).
  const auto reference = residuals({{"a", {1, 2, 3}}, {"b", {10, 12}}}, {{"a", {4, 5}}, {"b", {11, 13}}});
  ASSERT_EQ(reference.size(), 2u);
  // A simulation whose "a" repeats agree exactly (mean 3): its own residual would floor the spread
  // and change the weight; this keeps the reference's. "b" is missing and counts as it was.
  const double se = std::sqrt(1.0 / 3.0 + 0.5 / 2.0);
  EXPECT_NEAR(chi_square_with_weights_of(reference, {{"a", {3, 3}}}), (1.0 / se) * (1.0 / se) + reference[1].t * reference[1].t,
              1e-12);
  EXPECT_NEAR(chi_square_with_weights_of(reference, {{"a", {4, 5}}, {"b", {11, 13}}}), chi_square(reference), 1e-12);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
