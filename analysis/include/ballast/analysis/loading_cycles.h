#pragma once
// Loading-unloading cycles of a compression test, found from the normal force alone.
//
// Hysteresis between two thresholds, fractions of the force range: a cycle begins when the force
// climbs above high (from below low, or at the start) and ends when it falls below low again. Its
// peak is the largest force in between; its loading branch runs from the smallest force since the
// previous peak (the start for the first cycle) up to that peak. Holds and manual over- and
// undershoots inside a branch stay in it.
#include <cstddef>
#include <span>
#include <vector>

namespace ballast::analysis {

struct CycleDetection {
  double high_fraction = 0.9;  // of (max - min) above min
  double low_fraction = 0.5;
};

struct LoadingCycle {
  std::size_t trough = 0;  // first sample of the loading branch
  std::size_t peak = 0;    // last sample of the loading branch
};

// Throws AnalysisError for bad input, constant force, or fractions not 0 < low < high < 1.
std::vector<LoadingCycle> detect_loading_cycles(std::span<const double> force, const CycleDetection& detection = {});

}  // namespace ballast::analysis
