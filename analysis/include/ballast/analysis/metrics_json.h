#pragma once
// Metrics as JSON in the paper's units; each key carries its unit (B_kN_per_mm, psi_deg, ...).
#include <nlohmann/json.hpp>

#include "ballast/analysis/alignment.h"
#include "ballast/analysis/compression_metrics.h"
#include "ballast/analysis/comparison.h"
#include "ballast/analysis/shear_metrics.h"
#include "ballast/analysis/time_shifted_median.h"

namespace ballast::analysis {

nlohmann::json to_json(const CompressionMetrics& m);
nlohmann::json to_json(const CompressionSettings& s);
nlohmann::json to_json(const TimeShiftOptions& o);
nlohmann::json to_json(const ShearWindow& w);
nlohmann::json to_json(const CompressionComparison& c);
nlohmann::json to_json(const ShearComparison& c);

}  // namespace ballast::analysis
