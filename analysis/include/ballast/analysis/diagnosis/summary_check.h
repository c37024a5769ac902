#pragma once
// Whether the paper's own summary checks would see a planted mechanism (issue 11, item 6: plants "at
// magnitudes where B, psi and phi stay inside the experimental scatter"). B of every compression test
// and psi and phi of every shear test of the concealed recordings, against the same programme run
// without the mechanism on the same specimen seeds. The paper states the experimental scatter as
// the range over the repeats (Sect. 2.1: Calcite's B from 273 to 559 kN/mm), so a metric is inside
// where the planted repeats' mean lies inside the range of the unplanted repeats, and a plant is
// hidden where every metric is.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/analysis/diagnosis/features.h"

namespace ballast::analysis::diagnosis {

struct SummaryMetric {
  std::string key;  // "B", "psi at 0.4 kN", "phi at 0.4 kN"
  double planted_mean = 0;
  double unplanted_min = 0, unplanted_max = 0;
  std::string unit;   // for display
  double to_unit = 1;  // SI x to_unit = displayed
  bool inside() const { return planted_mean >= unplanted_min && planted_mean <= unplanted_max; }
};

struct SummaryCheck {
  std::vector<SummaryMetric> metrics;
  bool hidden() const;  // every metric inside, and at least one compared
  std::string words() const;  // "hidden from B, psi and phi" or which metrics show it, with numbers
  nlohmann::json to_json() const;
};

// Metrics that both sides have at least one repeat of: B, then phi and psi by load.
SummaryCheck summary_check(const std::vector<Recording>& planted, const std::vector<Recording>& unplanted,
                           const FeatureSettings& settings);

}  // namespace ballast::analysis::diagnosis
