#pragma once
// The blind benchmark: every case's concealed recordings are generated first, by runners of their
// own side by side; then, case by case, a diagnosis that reads nothing but those recordings runs
// with another runner (the disk cache they share is keyed by what each asks for, so it cannot
// carry the planted truth across), and the scorer compares. Each planted case is also generated
// without its mechanism (<work>/<case>/unplanted, the null case's runs), to say whether the paper's
// summary checks would see it.
#include <filesystem>
#include <string>
#include <vector>

#include "ballast/analysis/diagnosis/concealed.h"
#include "ballast/analysis/diagnosis/summary_check.h"
#include "ballast/analysis/diagnosis/truth_check.h"

namespace ballast::analysis::diagnosis {

struct BenchmarkSettings {
  std::filesystem::path work;              // <work>/<case>/recordings, truth.json, diagnosis.json
  std::filesystem::path cache;             // simulation cache ("" for none)
  std::string specimen_model = "calcite_cdm";  // the study's model whose recipe makes the specimens
  dem::ModelVariant base;                  // the model the diagnosis starts from (and the plant's base)
  std::vector<ConcealedCase> cases;
  std::vector<TestRequest> tests;          // which tests the recordings hold
  ConcealmentNoise noise;
  DiagnosisSettings diagnosis;
};

struct BenchmarkCaseResult {
  ConcealedCase planted;
  Diagnosis diagnosis;
  Score score;
  // The plant's B, psi and phi against the same programme without it (not for the null cases).
  std::optional<SummaryCheck> summary;
  // The true model's Eq. 1 errors against the recordings on the diagnosis's seeds (not for the null cases).
  std::optional<CurveErrors> floor;
  // Whether the true model itself would pass the diagnosis's gates (not for the null cases).
  std::optional<TruthCheck> truth;
  double wall_seconds = 0;  // its diagnosis, floor and truth check, once the recordings are made
};

struct BenchmarkResult {
  std::vector<BenchmarkCaseResult> cases;
  ConcealmentNoise noise;  // the concealed recordings' draw: another noise seed is another benchmark
  double generation_seconds = 0;  // every case's concealed recordings, made first (the cases' own times follow it)
  bool all_pass() const;
  std::string markdown() const;
  nlohmann::json to_json() const;
};

BenchmarkResult blind_benchmark(const Study& study, const BenchmarkSettings& settings);

// A planted case judged without a diagnosis: whether the paper's summary checks would see it, and
// whether its own truth earns a finding (truth_check.h). A case worth benchmarking is both hidden
// and detectable; this is how a case's magnitude is chosen.
struct PlantJudgement {
  ConcealedCase planted;
  SummaryCheck summary;
  TruthCheck truth;
  bool fit() const { return summary.hidden() && truth.detectable(); }
};

struct PlantsResult {
  std::vector<PlantJudgement> cases;
  std::vector<std::uint64_t> seeds, held_out_seeds;  // where the truth was judged
  bool all_fit() const;
  std::string markdown() const;
  nlohmann::json to_json() const;
};

// Every case's concealed recordings (as blind_benchmark makes them), then each planted case judged
// on the diagnosis settings' seeds and held-out seeds; the null cases are left out.
PlantsResult judge_plants(const Study& study, const BenchmarkSettings& settings);

// Its first step: every case's concealed recordings (<work>/<case>/recordings and truth.json, and a
// planted case's unplanted twin under <work>/<case>/unplanted), the cases' generators side by side,
// one per thread. A generator itself runs its tests in turn, since its noise and jitter are one
// random stream whose draws for a test follow the length of the test before: the recordings have
// the bits of each case's generator run alone.
void make_every_concealed(const Study& study, const BenchmarkSettings& settings);

// The study's model as a variant (material and law), e.g. "calcite_cdm" or "calcite_hm".
dem::ModelVariant model_variant(const Study& study, const std::string& model);

}  // namespace ballast::analysis::diagnosis
