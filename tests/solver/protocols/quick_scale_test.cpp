// The quick profile's specimen (scenes.h: 120 mm box, about 265 clumps) under the configured time
// scaling: the servo's tolerances of issue 8 (within 1 % in holds, 2 % while shearing), no sphere
// leaving the box, the inertial number reached, and the rate-halving check: halving every rate
// (loading_rate_scale 1000 -> 500, and the servo's inertial-number cap with it) changes B, psi and
// phi by less than 3 %. Windows are the paper's (B: 15-25 kN; psi, phi: 15-25 mm of 30 mm) scaled to
// the quick box (forces x 0.16, shear path x 1/2.5 as config/paper.json's comparison section).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "ballast/analysis/compression_metrics.h"
#include "ballast/analysis/shear_metrics.h"
#include "ballast/dem/control/force_servo.h"
#include "ballast/dem/protocols/test_run.h"
#include "scenes.h"

namespace ballast::dem {
namespace {

constexpr scenes::Scale quick = scenes::Scale::quick;

Study at_rate(double factor) {
  const Study base = scenes::study(quick);
  return scenes::study(quick, {{"simulation",
                                {{"loading_rate_scale", base.simulation.loading_rate_scale * factor},
                                 {"servo", {{"max_inertial_number", base.simulation.servo.max_inertial_number * factor}}}}}});
}

struct Watch {
  std::size_t escapes = 0, hold_samples = 0, segment = 0;
  double worst_hold = 0;

  RunControl control() {
    RunControl c;
    c.on_sample = [this](const Simulation& sim, const Rig& rig) {
      escapes += worst_escape(sim, rig).distance > 0;
      const LoadProgramme& p = dynamic_cast<const ForceServo&>(*sim.wall_group(rig.plate).driver).programme();
      if (p.ramping() || p.finished() || p.target() == 0) return;
      if (p.segment() != segment) {  // a hold's first sample: the ramp's transient (tiny_tests.cpp)
        segment = p.segment();
        return;
      }
      ++hold_samples;
      worst_hold = std::max(worst_hold, std::abs(sim.wall_group(rig.plate).force.z() - p.target()) / p.target());
    };
    return c;
  }
};

double largest(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

double relative_change(double a, double b) { return std::abs(b - a) / std::abs(a); }

TEST(QuickScale, CompressionHoldsAndHalvingTheRateChangesBLittle) {
  analysis::CompressionSettings window;
  window.force_lo = 0.16 * 15e3;
  window.force_hi = 0.16 * 25e3;
  window.settlement_force = 0.16 * 17.5e3;
  double b[2], reloading[2];
  for (int k = 0; k < 2; ++k) {
    const Study study = at_rate(k == 0 ? 1.0 : 0.5);
    Watch watch;
    const Recording r = run_test(scenes::rig(study, quick, study.material("calcite"), "cdm"), compression_plan(study),
                                 watch.control())
                            .recording;
    const analysis::CompressionMetrics m =
        analysis::compression_metrics(r.values(channel::normal_force), r.values(channel::vertical_path), window);
    b[k] = m.stiffness;
    reloading[k] = m.branch_stiffness.empty() ? 0.0 : m.branch_stiffness.back().value_or(0.0);
    const std::string tag = k == 0 ? "" : "_half_rate";
    RecordProperty("B_N_per_m" + tag, std::to_string(b[k]));
    // B is fitted over the loading branches; the loose specimen's first (virgin) branch, where clumps
    // rearrange, dominates it. The last (reloading) branch's slope is recorded beside it.
    RecordProperty("last_branch_slope_N_per_m" + tag, std::to_string(reloading[k]));
    RecordProperty("largest_inertial_number" + tag, std::to_string(largest(r.values(channel::inertial_number))));
    RecordProperty("worst_hold_deviation" + tag, std::to_string(watch.worst_hold));
    EXPECT_EQ(watch.escapes, 0u);
    EXPECT_GT(watch.hold_samples, 100u);
    EXPECT_LT(watch.worst_hold, 0.01);
  }
  RecordProperty("B_relative_change", std::to_string(relative_change(b[0], b[1])));
  RecordProperty("last_branch_slope_relative_change", std::to_string(relative_change(reloading[0], reloading[1])));
  EXPECT_LT(relative_change(b[0], b[1]), 0.03);
}

TEST(QuickScale, ShearHoldsTheLoadAndHalvingTheRateChangesPsiAndPhiLittle) {
  const analysis::ShearWindow window{15e-3 / 2.5, 25e-3 / 2.5};
  const double load = 0.16 * 20e3;
  double psi[2], phi[2];
  for (int k = 0; k < 2; ++k) {
    const Study study = at_rate(k == 0 ? 1.0 : 0.5);
    Watch watch;
    const Recording r = run_test(scenes::rig(study, quick, study.material("calcite"), "cdm"), shear_plan(study, load),
                                 watch.control())
                            .recording;
    const auto& s = r.values(channel::shear_path);
    psi[k] = analysis::dilation_angle(s, analysis::dilation_of(r.values(channel::vertical_path)), window);
    phi[k] = analysis::secant_friction_angle(s, r.values(channel::shear_force), load, window);
    double worst = 0;
    for (double f : r.values(channel::normal_force)) worst = std::max(worst, std::abs(f - load) / load);
    const std::string tag = k == 0 ? "" : "_half_rate";
    RecordProperty("psi_deg" + tag, std::to_string(psi[k] * 180 / std::numbers::pi));
    RecordProperty("phi_deg" + tag, std::to_string(phi[k] * 180 / std::numbers::pi));
    RecordProperty("largest_inertial_number" + tag, std::to_string(largest(r.values(channel::inertial_number))));
    RecordProperty("worst_shear_deviation" + tag, std::to_string(worst));
    EXPECT_EQ(watch.escapes, 0u);
    EXPECT_LT(worst, 0.02);
    EXPECT_LT(largest(r.values(channel::inertial_number)), 1e-3);
  }
  RecordProperty("psi_relative_change", std::to_string(relative_change(psi[0], psi[1])));
  RecordProperty("phi_relative_change", std::to_string(relative_change(phi[0], phi[1])));
  EXPECT_LT(relative_change(psi[0], psi[1]), 0.03);
  EXPECT_LT(relative_change(phi[0], phi[1]), 0.03);
}

}  // namespace
}  // namespace ballast::dem
