#include "ballast/analysis/diagnosis/held_out.h"

#include <algorithm>
#include <sstream>

#include "ballast/analysis/error.h"

namespace ballast::analysis::diagnosis {

HeldOut judge_held_out(std::vector<std::uint64_t> seeds, double null_chi2, std::size_t features,
                       std::vector<HeldOutCandidate> candidates, const RankSettings& settings) {
  if (features == 0) throw AnalysisError("judge_held_out: no features on the held-out seeds");
  HeldOut h{std::move(seeds), null_chi2, features, std::move(candidates), false, ""};
  for (HeldOutCandidate& c : h.candidates) c.criterion = criterion(c.chi2, c.parameters, features);
  std::stable_sort(h.candidates.begin(), h.candidates.end(),
                   [](const HeldOutCandidate& a, const HeldOutCandidate& b) { return a.criterion < b.criterion; });
  std::ostringstream why;
  why << "on seeds the refit did not see (";
  for (std::size_t k = 0; k < h.seeds.size(); ++k) why << (k ? " " : "") << h.seeds[k];
  why << ") ";
  if (h.candidates.empty()) {
    why << "no refitted candidate was simulated";
  } else {
    const HeldOutCandidate& best = h.candidates.front();
    const double gain = null_chi2 - best.criterion;
    h.confirmed = gain >= settings.evidence;
    why << best.mechanism << (h.confirmed ? " beats" : " does not beat") << " the unchanged model by "
        << settings.evidence << " on the criterion (it gains " << gain << "; chi-square " << null_chi2 << " -> "
        << best.chi2 << ")";
  }
  h.reason = why.str();
  return h;
}

nlohmann::json HeldOut::to_json() const {
  nlohmann::json j = {{"seeds", seeds}, {"null_chi2", null_chi2}, {"features", features},
                      {"confirmed", confirmed}, {"reason", reason}, {"candidates", nlohmann::json::array()}};
  for (const HeldOutCandidate& c : candidates)
    j["candidates"].push_back({{"mechanism", c.mechanism}, {"chi2", c.chi2}, {"criterion", c.criterion}});
  return j;
}

}  // namespace ballast::analysis::diagnosis
