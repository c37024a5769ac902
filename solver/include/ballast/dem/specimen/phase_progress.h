#pragma once
#include <cstdint>
#include <functional>
#include <string>

namespace ballast::dem {

// What a long specimen phase reports now and then, for a progress line with an ETA.
struct PhaseProgress {
  std::string phase;        // "settling", "pre-compaction"
  double time = 0;          // s, simulated
  std::uint64_t steps = 0;  // in this phase
  double done = 0;          // 0..1, the phase's own estimate of how far it is
  std::string status;       // what the phase is waiting for, in words
};

using ProgressFn = std::function<void(const PhaseProgress&)>;

}  // namespace ballast::dem
