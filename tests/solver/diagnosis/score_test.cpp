// The blind benchmark's scorer on a hand-made diagnosis: which Eq. 1 reduction decides the pass.
#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "ballast/analysis/diagnosis/concealed.h"

namespace ballast::analysis::diagnosis {
namespace {

CurveErrors errors(double compression, double shear) {
  CurveErrors e;
  e.compression_path = compression;
  e.shear_force[400] = shear;
  return e;
}

// Frame compliance planted at 3e-7 m/N and found at 3.1e-7; the compression error falls from 0.08
// to 0.02, the shear error (0.22: noise and jitter, the same for every model) stays.
Diagnosis found_compliance() {
  Diagnosis d;
  d.ranking.finding = true;
  d.ranking.candidates.push_back({"frame_compliance", 1, 1.0, 1.5, 0.99, 4.0, true});
  Refit r;
  r.mechanism = "frame_compliance";
  r.names = {"compliance"};
  r.values = {3.1e-7};
  d.refit = r;
  d.errors_before = errors(0.08, 0.22);
  d.errors_after = errors(0.02, 0.22);
  return d;
}

const nlohmann::json kTruth = {
    {"mechanism", "frame_compliance"}, {"parameters", {{"compliance", 3e-7}}}, {"main_parameter", "compliance"}};

TEST(DiagnosisScore, TheFloorTakesTheNoiseNoModelRemovesOutOfTheReduction) {
  // The true model leaves 0.015 + 0.22: of the 0.065 above it, 0.06 was removed.
  const Score s = score(found_compliance(), kTruth, errors(0.015, 0.22));
  EXPECT_TRUE(s.ranked_first);
  EXPECT_NEAR(*s.parameter_error, 0.1e-7 / 3e-7, 1e-12);
  EXPECT_NEAR(*s.error_reduction, 1 - 0.24 / 0.30, 1e-12);
  EXPECT_NEAR(*s.reducible_reduction, 1 - 0.005 / 0.065, 1e-12);
  EXPECT_TRUE(s.pass);
}

TEST(DiagnosisScore, WithoutAFloorTheTotalDecides) {
  const Score s = score(found_compliance(), kTruth);
  EXPECT_FALSE(s.reducible_reduction.has_value());
  EXPECT_NEAR(*s.error_reduction, 0.2, 1e-12);
  EXPECT_FALSE(s.pass);
}

TEST(DiagnosisScore, NothingAboveTheFloorIsNoPass) {
  // Recordings that the unchanged model already fits as well as the true one: nothing to reduce.
  const Score s = score(found_compliance(), kTruth, errors(0.09, 0.22));
  EXPECT_FALSE(s.reducible_reduction.has_value());
  EXPECT_FALSE(s.pass);
}

// The whole catalogue's creep case (twelfth sitting, rounded): the compression path falls from 0.107
// to 0.049 against the true model's 0.061, while a shear curve's chaos leaves the true model at
// 0.806 against the unchanged model's 0.257. Summed, the floor (0.867) lies above the start (0.364),
// and the reduction of the total could not tell a right refit from a wrong one.
TEST(DiagnosisScore, ACurveTheTrueModelFitsWorseHasNothingToReduce) {
  Diagnosis d = found_compliance();
  d.errors_before = errors(0.107, 0.257);
  d.errors_after = errors(0.049, 0.724);
  const Score right = score(d, kTruth, errors(0.061, 0.806));
  ASSERT_TRUE(right.reducible_reduction.has_value());
  EXPECT_NEAR(*right.reducible_reduction, 1.0, 1e-12) << "no curve above the true model's";
  EXPECT_TRUE(right.pass);
  // Where the refit leaves more than the true model on the shear curve, that counts against it:
  // 0.9 - 0.806 left against the compression path's 0.046 reducible.
  d.errors_after = errors(0.049, 0.9);
  const Score worse = score(d, kTruth, errors(0.061, 0.806));
  EXPECT_NEAR(*worse.reducible_reduction, 1 - (0.9 - 0.806) / (0.107 - 0.061), 1e-12);
  EXPECT_FALSE(worse.pass);
}

TEST(DiagnosisScore, TheMainParameterIsTheJointRefitsWhereItsPartnersWereKept) {
  Diagnosis d = found_compliance();
  PartnerRefit p;
  p.mechanism = "frame_compliance";
  p.main_before = 3.1e-7;
  p.main_after = 2.7e-7;
  d.partners = p;
  EXPECT_NEAR(*score(d, kTruth).parameter_error, 0.1e-7 / 3e-7, 1e-12) << "not kept: the main refit's";
  d.partners->kept = true;
  EXPECT_NEAR(*score(d, kTruth).parameter_error, 0.3e-7 / 3e-7, 1e-12);
}

// A frame-compliance case whose diagnosis found it, for the benchmark's table.
BenchmarkCaseResult found_case(const std::string& name) {
  BenchmarkCaseResult c;
  c.planted = {name, "frame_compliance", kTruth.at("parameters"), ""};
  c.diagnosis = found_compliance();
  return c;
}

TEST(DiagnosisScore, TheBenchmarkTableSaysWhetherTheFindingHeldOnHeldOutSeeds) {
  BenchmarkCaseResult held = found_case("held");
  held.diagnosis.held_out = judge_held_out({5}, 100, 10, {{"frame_compliance", 1, 1, 0}});
  BenchmarkCaseResult refuted = held;
  refuted.planted.name = "refuted";
  refuted.diagnosis.held_out = judge_held_out({5}, 1, 10, {{"frame_compliance", 1, 1, 0}});
  refuted.diagnosis.ranking.finding = false;
  BenchmarkCaseResult none = held;
  none.planted.name = "none";
  none.diagnosis.held_out.reset();
  const std::string md = BenchmarkResult{{held, refuted, none}, {}}.markdown();
  EXPECT_NE(md.find("| held | frame_compliance | - | - | frame_compliance | yes | confirmed |"), std::string::npos) << md;
  EXPECT_NE(md.find("| refuted | frame_compliance | - | - | frame_compliance | no | refuted |"), std::string::npos) << md;
  EXPECT_NE(md.find("| none | frame_compliance | - | - | frame_compliance | yes | - |"), std::string::npos) << md;
}

TEST(DiagnosisScore, TheBenchmarkTableSaysWhetherThePlantWasHiddenFromTheSummaryChecks) {
  BenchmarkCaseResult hidden = found_case("hidden");
  hidden.summary = SummaryCheck{{{"B", 2.5e5, 1e5, 4e5, "kN/mm", 1e-6}}};
  BenchmarkCaseResult visible = hidden;
  visible.planted.name = "visible";
  visible.summary = SummaryCheck{{{"B", 5e5, 1e5, 4e5, "kN/mm", 1e-6}}};
  const std::string md = BenchmarkResult{{hidden, visible}, {}}.markdown();
  EXPECT_NE(md.find("| hidden | frame_compliance | yes |"), std::string::npos) << md;
  EXPECT_NE(md.find("| visible | frame_compliance | **no** |"), std::string::npos) << md;
  EXPECT_NE(md.find("The plant is visible to the summary checks: B 0.5 kN/mm outside 0.1-0.4."), std::string::npos) << md;
  const BenchmarkResult one{{hidden}, {}};
  EXPECT_TRUE(one.to_json().at("cases").at(0).at("summary_check").at("hidden").get<bool>());
}

// The truth check of a case whose true model gains 19.9 on the first seeds and 3 on the held-out ones.
TruthCheck truth_short_on_held_out() {
  TruthCheck t;
  t.refit_seeds = {{1, 2}, 3, 21, 0, 19.9, true};
  t.held_out = TruthOnSeeds{{3, 4}, 3, 4.1, 0, 3.0, false};
  return t;
}

TEST(DiagnosisScore, TheBenchmarkTableSaysWhetherTheTruthItselfWasDetectable) {
  BenchmarkCaseResult below = found_case("below");
  below.truth = truth_short_on_held_out();
  BenchmarkCaseResult above = found_case("above");
  above.truth = truth_short_on_held_out();
  above.truth->held_out->beats_null = true;
  const std::string md = BenchmarkResult{{below, above}, {}}.markdown();
  EXPECT_NE(md.find("| below | frame_compliance | - | **no** | frame_compliance |"), std::string::npos) << md;
  EXPECT_NE(md.find("| above | frame_compliance | - | yes | frame_compliance |"), std::string::npos) << md;
  const BenchmarkResult one{{below}, {}};
  EXPECT_FALSE(one.to_json().at("cases").at(0).at("truth_check").at("detectable").get<bool>());
}

TEST(DiagnosisScore, APlantIsFitForTheBenchmarkOnlyWhereHiddenAndDetectable) {
  const SummaryCheck inside{{{"B", 2.5e5, 1e5, 4e5, "kN/mm", 1e-6}}}, outside{{{"B", 5e5, 1e5, 4e5, "kN/mm", 1e-6}}};
  TruthCheck detectable = truth_short_on_held_out();
  detectable.held_out->beats_null = true;
  const ConcealedCase c{"c", "frame_compliance", kTruth.at("parameters"), ""};
  PlantsResult r{{{c, inside, detectable}}, {1, 2}, {3, 4}};
  EXPECT_TRUE(r.all_fit());
  r.cases.push_back({c, outside, detectable});
  EXPECT_FALSE(r.all_fit()) << "visible to B";
  r.cases.back() = {c, inside, truth_short_on_held_out()};
  EXPECT_FALSE(r.all_fit()) << "the truth refuted on the held-out seeds";
  const std::string md = r.markdown();
  EXPECT_NE(md.find("| c | frame_compliance {\"compliance\":3e-07} | yes | 19.9 | 3 | no | **no** |"), std::string::npos) << md;
  EXPECT_NE(md.find("on seeds 1 2 and again on seeds 3 4"), std::string::npos) << md;
  EXPECT_FALSE(r.to_json().at("all_fit").get<bool>());
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
