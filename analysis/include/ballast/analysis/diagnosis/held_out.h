#pragma once
// The refitted candidates judged on specimens the refit did not see. A refit is a minimum over
// simulations that the specimens' chaos rerolls, so its chi-square is biased low: in a null case on
// the tiny box's denser specimens, four refits ran and the best left 21.1 of 35.9, a finding by the
// ranking's criterion with nothing planted. On held-out seeds the base and each refitted variant are
// simulated once more and compared with the recordings; the candidate with the least chi-square
// there is the finding if it beats the unchanged model there by the ranking's evidence on the same
// criterion (BIC, attribution.h). This is the cross-validation across repeats that issue 11 names.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/analysis/diagnosis/attribution.h"

namespace ballast::analysis::diagnosis {

struct HeldOutCandidate {
  std::string mechanism;
  std::size_t parameters = 1;
  double chi2 = 0;  // on the held-out seeds, with the held-out base's weights
  double criterion = 0;
};

struct HeldOut {
  std::vector<std::uint64_t> seeds;
  double null_chi2 = 0;   // the unchanged model on the held-out seeds
  std::size_t features = 0;
  std::vector<HeldOutCandidate> candidates;  // best (lowest criterion) first
  bool confirmed = false;
  std::string reason;

  nlohmann::json to_json() const;
};

// Sorts the candidates by criterion (their criterion is filled in) and decides.
HeldOut judge_held_out(std::vector<std::uint64_t> seeds, double null_chi2, std::size_t features,
                       std::vector<HeldOutCandidate> candidates, const RankSettings& settings = {});

}  // namespace ballast::analysis::diagnosis
