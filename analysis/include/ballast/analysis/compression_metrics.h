#pragma once
// The compression test's characteristics (paper Sect. 2.1 and 4), in SI units. Definitions in
// analysis/README.md.
#include <optional>
#include <span>
#include <vector>

#include "ballast/analysis/loading_cycles.h"

namespace ballast::analysis {

struct CompressionSettings {
  double force_lo = 15e3;           // N, B's window (paper: 15 to 25 kN)
  double force_hi = 25e3;           // N
  double settlement_force = 17.5e3; // N, where successive loading branches are compared
  double initial_peak_fraction = 0.98;  // of the first peak: where the initial path ends
  CycleDetection cycles;
};

struct CompressionMetrics {
  double stiffness = 0;                                 // B [N/m], common slope of all branches
  std::vector<std::optional<double>> branch_stiffness;  // [N/m] per loading branch, if fittable
  std::vector<double> settlement_points;  // [m] path where each branch first reaches settlement_force
  std::vector<double> settlements;        // [m] increments between consecutive cycles
  double initial_path = 0;                // [m] from the first sample to the first peak
  std::vector<LoadingCycle> cycles;
};

// B alone: least-squares slope of force over path on the loading branches between force_lo and
// force_hi, one intercept per branch. Throws when no branch has two samples in the window.
double loading_stiffness(std::span<const double> force, std::span<const double> path,
                         const std::vector<LoadingCycle>& cycles, double force_lo, double force_hi,
                         std::vector<std::optional<double>>* per_branch = nullptr);

// Everything above. `force` [N] and `path` [m, settlement positive] of one test or a median.
CompressionMetrics compression_metrics(std::span<const double> force, std::span<const double> path,
                                       const CompressionSettings& settings = {});

}  // namespace ballast::analysis
