#pragma once
// What the planted truth itself earns by the diagnosis's own rules; the scorer's check, since only
// it knows the truth. A diagnosis that found the planted mechanism at exactly its planted value
// would still need that variant to beat the unchanged model by the ranking's evidence on the
// criterion (attribution.h), on the refit's seeds and again on the held-out ones (held_out.h).
// Where the truth does not, the case lies below what the box and the number of seeds can detect:
// the specimens' chaos outweighs the plant, and a failed case says nothing of the diagnosis.
#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/analysis/diagnosis/diagnose.h"

namespace ballast::analysis::diagnosis {

struct TruthOnSeeds {
  std::vector<std::uint64_t> seeds;
  std::size_t features = 0;
  double null_chi2 = 0;   // the unchanged model against the recordings
  double truth_chi2 = 0;  // the true model, with the unchanged model's weights (infinite: its runs stopped)
  double gain = 0;        // null_chi2 - criterion(truth_chi2, 1 parameter, features)
  bool beats_null = false;  // gain >= the ranking's evidence
  nlohmann::json to_json() const;
};

struct TruthCheck {
  TruthOnSeeds refit_seeds;
  std::optional<TruthOnSeeds> held_out;  // where the diagnosis holds seeds out
  // The truth would be a finding confirmed where the diagnosis's would have to be.
  bool detectable() const { return refit_seeds.beats_null && (!held_out || held_out->beats_null); }
  std::string words() const;
  nlohmann::json to_json() const;
};

// The truth judged against the unchanged model's residuals `before` on `seeds` (their standard
// errors weigh both chi-squares); truth: its features there, none where its runs stopped.
TruthOnSeeds judge_truth(std::vector<std::uint64_t> seeds, const std::vector<Residual>& before,
                         const std::optional<FeatureTable>& truth, const RankSettings& settings);

// The truth and the unchanged model simulated on the diagnosis's seeds and on its held-out seeds.
TruthCheck check_truth(VariantRunner& runner, const dem::ModelVariant& base, const dem::ModelVariant& truth,
                       const std::vector<Recording>& recordings, const DiagnosisSettings& settings);

}  // namespace ballast::analysis::diagnosis
