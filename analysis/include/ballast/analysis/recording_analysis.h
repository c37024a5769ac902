#pragma once
// The procedures on ballast::Recording (results schema): what the `analyse` program and other
// modules call. Medians come back as recordings with the schema's channel names.
#include <string>
#include <vector>

#include "ballast/analysis/compression_metrics.h"
#include "ballast/analysis/shear_median.h"
#include "ballast/analysis/shear_metrics.h"
#include "ballast/analysis/time_shifted_median.h"
#include "ballast/recording.h"

namespace ballast::analysis {

// Views of a recording's channels; throw AnalysisError naming `name` (e.g. the file) and the
// missing channel.
ForcePathSeries force_path_of(const Recording& r, const std::string& name);
ShearSeries shear_series_of(const Recording& r, const std::string& name);

// Throws unless all recordings are of `kind` and share ballast (and, for shear, normal load).
void require_one_group(const std::vector<Recording>& recordings, const std::vector<std::string>& names,
                       TestKind kind);

// channels time, normal_force, vertical_path on the reference's time.
Recording to_recording(const TimeShiftedMedian& m, const std::vector<Recording>& inputs,
                       const nlohmann::json& parameters);
// channels shear_path, shear_force, vertical_path, [normal_force], contributors (1).
Recording to_recording(const ShearMedian& m, const std::vector<Recording>& inputs,
                       const nlohmann::json& parameters);

// The normal load for phi: the recording's nominal load, else the median measured normal force.
double normal_load_of(const Recording& r, const std::string& name);

}  // namespace ballast::analysis
