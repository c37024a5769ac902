// Physical trends of the simulated tests on one tiny specimen (scenes.h), each with a wide contrast
// of one parameter: the compression slope B grows with Young's modulus (paper Sect. 4: "increasing E
// increases the slope in the compression test"), the secant friction angle grows with the inter-particle
// friction (Sect. 4: mu "is the key parameter for residual shear force"), and the dilation falls as
// the normal load rises (Sect. 2.2: "the lower the applied normal force the stronger is the dilation").
// B, phi and the dilation are computed with analysis/ as for the paper's tables.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "ballast/analysis/compression_metrics.h"
#include "ballast/analysis/shear_metrics.h"
#include "ballast/dem/protocols/test_run.h"
#include "scenes.h"

namespace ballast::dem {
namespace {

constexpr scenes::Scale tiny = scenes::Scale::tiny;

Recording run(const Study& study, const Material& m, const TestPlan& plan) {
  return run_test(scenes::rig(study, tiny, m, "cdm"), plan, {}).recording;
}

// B's window: the paper's 15-25 kN scaled by the tiny box's area (0.04). The slope of the last
// (reloading) branch: the tiny specimen's virgin branch is ruled by clumps falling into gaps.
double slope(const Recording& r) {
  analysis::CompressionSettings s;
  s.force_lo = 0.6e3;
  s.force_hi = 1.0e3;
  s.settlement_force = 0.7e3;
  const analysis::CompressionMetrics m =
      analysis::compression_metrics(r.values(channel::normal_force), r.values(channel::vertical_path), s);
  EXPECT_EQ(m.branch_stiffness.size(), 2u);  // the tiny programme's two cycles
  return m.branch_stiffness.back().value_or(0.0);
}

TEST(Trends, CompressionSlopeGrowsWithYoungsModulus) {
  const Study study = scenes::study(tiny);
  Material soft = study.material("calcite"), stiff = soft;
  soft.young = 30e9;
  stiff.young = 120e9;
  const double b_soft = slope(run(study, soft, compression_plan(study)));
  const double b_stiff = slope(run(study, stiff, compression_plan(study)));
  RecordProperty("B_30GPa_N_per_m", std::to_string(b_soft));
  RecordProperty("B_120GPa_N_per_m", std::to_string(b_stiff));
  EXPECT_GT(b_stiff, b_soft);
}

TEST(Trends, SecantFrictionAngleGrowsWithFriction) {
  const Study study = scenes::study(tiny);
  Material slippery = study.material("calcite"), rough = slippery;
  slippery.friction = 0.2;
  rough.friction = 0.8;
  const double load = 0.8e3;
  const analysis::ShearWindow window{2.5e-3, 5e-3};  // the second half of the tiny 5 mm path
  auto phi = [&](const Material& m) {
    const Recording r = run(study, m, shear_plan(study, load));
    return analysis::secant_friction_angle(r.values(channel::shear_path), r.values(channel::shear_force), load, window);
  };
  const double low = phi(slippery), high = phi(rough);
  RecordProperty("phi_mu_0.2_deg", std::to_string(low * 180 / std::numbers::pi));
  RecordProperty("phi_mu_0.8_deg", std::to_string(high * 180 / std::numbers::pi));
  EXPECT_GT(high, low);
}

TEST(Trends, DilationFallsAsTheNormalLoadRises) {
  const Study study = scenes::study(tiny);
  const Material calcite = study.material("calcite");
  auto dilation = [&](double load) {
    const Recording r = run(study, calcite, shear_plan(study, load));
    return analysis::dilation_of(r.values(channel::vertical_path)).back();
  };
  const double light = dilation(0.4e3), heavy = dilation(1.2e3);
  RecordProperty("dilation_0.4kN_mm", std::to_string(light * 1e3));
  RecordProperty("dilation_1.2kN_mm", std::to_string(heavy * 1e3));
  EXPECT_GT(light, heavy);
}

}  // namespace
}  // namespace ballast::dem
