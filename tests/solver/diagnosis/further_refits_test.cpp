// A mechanism whose effect its sensitivity step does not show must still be found: a signature is
// linear in the strength, and on the tiny box rolling resistance's step (0.1) explained 0.7 % of
// what the planted 0.4 did (phi 20 -> 65 deg), so the refit, which took the ranking's first two
// candidates, never tried it. On request (refit_while_left; off by default, diagnose.h says why),
// further candidates are refitted while no refit explains that share of the chi-square, those
// whose signature explained nothing among them (from their step).
// The candidates are test doubles registered in this binary only, both frame compliances (the
// runner adds the deflection to the base run, so they cost no simulation of their own); the
// "recordings" are the diagnosis's own specimens seen through a frame of 1e-6 m/N, so that the
// answer is exact. On the tiny box of analysis/diagnosis/tiny-profile.json, compression only.
#include <algorithm>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "tiny_study.h"
#include "ballast/analysis/diagnosis/diagnose.h"

namespace ballast::analysis::diagnosis {
namespace {

constexpr double kPlanted = 1e-6;  // m/N

class TestCompliance : public dem::Mechanism {
 public:
  std::vector<dem::MechanismParameter> parameters(const dem::ModelVariant&) const override {
    return {{"compliance", "compliance", kStep, 1e-12, 1e-3}};
  }
  std::string description() const override { return "a test double"; }
  void apply(dem::ModelVariant& v, std::span<const double> values) const override { v.frame_compliance = seen(values[0]); }
  static constexpr double kStep = 1e-7;  // m/N

 private:
  virtual double seen(double value) const = 0;
};

// An effect that changes its sign with the strength: below three steps it stiffens the frame (a
// negative compliance of a tenth of the value), above it is the compliance itself. Its signature
// points away from the mismatch, so the ranking's amplitude is zero.
class WrongWayAtItsStep final : public TestCompliance {
  std::string name() const override { return "wrong_way_at_its_step"; }
  double seen(double value) const override { return value > 3 * kStep ? value : -value / 10; }
};

// Saturates at a fiftieth of the planted compliance: its signature explains some of the mismatch, no
// strength of it most.
class Saturating final : public TestCompliance {
  std::string name() const override { return "saturating"; }
  double seen(double value) const override { return std::min(value, kPlanted / 50); }
};

// At its step a thousandth of itself, so that no feature moves by 3 standard errors there; from a
// quarter of the planted compliance up, the compliance itself.
class FaintAtItsStep final : public TestCompliance {
  std::string name() const override { return "faint_at_its_step"; }
  double seen(double value) const override { return value < kPlanted / 4 ? value / 1000 : value; }
};

BALLAST_REGISTER_MECHANISM(WrongWayAtItsStep);
BALLAST_REGISTER_MECHANISM(Saturating);
BALLAST_REGISTER_MECHANISM(FaintAtItsStep);

const Candidate& candidate(const Diagnosis& d, const std::string& mechanism) {
  const auto& cs = d.ranking.candidates;
  const auto it = std::find_if(cs.begin(), cs.end(), [&](const Candidate& c) { return c.mechanism == mechanism; });
  if (it == cs.end()) throw std::runtime_error(mechanism + " is not in the ranking");
  return *it;
}

class DiagnosisFurtherRefits : public TinyDiagnosis {
 protected:
  void SetUp() override {
    dem::ModelVariant planted = base_;
    planted.frame_compliance = kPlanted;
    recordings_ = runner_.run_all(planted, {{TestKind::compression, 0, 1}, {TestKind::compression, 0, 2}});
    settings_.seeds = {1, 2};
    settings_.mechanisms = {"saturating", "wrong_way_at_its_step"};
  }
  std::vector<Recording> recordings_;
};

TEST_F(DiagnosisFurtherRefits, AMechanismItsStepMisrepresentsIsRefittedWhenNoRefitExplainsHalf) {
  settings_.refit_while_left = 0.5;
  const Diagnosis d = diagnose(runner_, base_, recordings_, settings_);
  EXPECT_EQ(d.ranking.candidates.size(), 2u);
  ASSERT_TRUE(d.refit.has_value()) << d.ranking.reason;
  EXPECT_EQ(d.refit->mechanism, "wrong_way_at_its_step") << d.markdown();
  // Exact up to the refit's stopping rule (a tenth of the parameter's logarithm, or chi-squares
  // within 1): the 25 %.
  EXPECT_NEAR(d.refit->values.front(), kPlanted, 0.25 * kPlanted);
  EXPECT_LT(d.refit->chi2_after, settings_.refit_while_left * d.refit->chi2_before);
  // The saturating double was refitted first, and left more than half.
  ASSERT_EQ(d.alternatives.size(), 1u);
  EXPECT_EQ(d.alternatives.front().mechanism, "saturating");
  EXPECT_GT(d.alternatives.front().chi2_after, settings_.refit_while_left * d.alternatives.front().chi2_before);
}

// With the refit on the features its candidate moves (refit_on_moved), a step that moves none says
// nothing about which ones: they are judged where the refit starts, at the ranking's guess of the
// strength (20 steps, its amplitude's clamp), where the double is the compliance itself.
TEST_F(DiagnosisFurtherRefits, AStepThatMovesNothingLeavesTheObjectiveToWhereTheRefitStarts) {
  settings_.mechanisms = {"faint_at_its_step"};
  settings_.refit_on_moved = 3;
  // The slopes' standard errors come from the stiff base's two specimens (slopes of 1e7-3e7 N/m
  // against the recordings' 9e5), so from 5e-7 to 3e-5 m/N the chi-square stays within 1 (0.24 to
  // 0.98, measured): the refit narrows to its 10 % only where it does not stop at the scatter.
  settings_.refit.tolerance = 1e-3;
  const Diagnosis d = diagnose(runner_, base_, recordings_, settings_);
  ASSERT_TRUE(d.refit.has_value()) << d.ranking.reason;
  EXPECT_TRUE(d.refit->objective_at_start);
  EXPECT_FALSE(d.refit->objective.empty());  // empty: every feature
  EXPECT_LT(d.refit->objective.size(), d.residuals.size());
  const auto& keys = d.refit->objective;
  EXPECT_NE(std::find(keys.begin(), keys.end(), "compression.loading_slope_low"), keys.end())
      << "a frame's compliance softens the loading branches";
  EXPECT_NEAR(d.refit->values.front(), kPlanted, 0.25 * kPlanted) << d.markdown();
  EXPECT_NE(d.markdown().find("features it moves where the refit starts (its step moved none)"), std::string::npos)
      << d.markdown();
}

TEST_F(DiagnosisFurtherRefits, OffByDefaultOnlyTheRankingsCandidatesAreRefitted) {
  ASSERT_EQ(settings_.refit_while_left, 0.0);
  const Diagnosis d = diagnose(runner_, base_, recordings_, settings_);
  EXPECT_FALSE(candidate(d, "wrong_way_at_its_step").refitted);
  EXPECT_EQ(candidate(d, "wrong_way_at_its_step").amplitude, 0.0);
  EXPECT_TRUE(candidate(d, "saturating").refitted);
  if (d.refit) {
    EXPECT_EQ(d.refit->mechanism, "saturating");
  }
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
