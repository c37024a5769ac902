#pragma once
// Samples a running test into the results schema's channels (common/include/ballast/recording.h):
//   time [s] simulated; normal_force [N] on the plate; vertical_path [m] = the plate's descent since
//   recording began (positive = settlement, so dilation in the shear test is negative); plate_tilt
//   [rad] = the angle between the plate and the horizontal (zero unless it sits on a tilt seat; the
//   laboratory's four position sensors give the same angle, data/parse_recording.h);
//   yielding_ratio, sliding_ratio [1], mean_contact_force [N] (the engine's contact statistics);
//   porosity [1] = 1 - solid volume / (box area x plate height); inertial_number [1]
//   (inertial_number.h): the largest over the windows that watch() closed since the previous sample;
//   shear tests add shear_path [m] = the lower frame's travel and shear_force [N] = the horizontal
//   force of the specimen on the fixed upper frame and the plate.
// Its state goes into checkpoints so that a resumed run records exactly what an uninterrupted one does.
//
// Why a peak over windows and not the mean speed over the sample interval: a small specimen gives
// way in collapses shorter than the interval, and the mean hides them. Measured on quick specimen 8
// under 3.2 kN of shear: I above 1e-3 for 0.6 ms, F_n 2.7 % below the load, inside a 2 ms interval
// whose mean I was 6.6e-4.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/dem/protocols/test_rig.h"
#include "ballast/dem/simulation.h"
#include "ballast/recording.h"

namespace ballast::dem {

// Windows of the inertial number per sample interval: the quick profile's 2 ms interval then has
// 0.2 ms windows, a third of the collapse above.
inline constexpr std::uint64_t inertial_windows_per_sample = 10;

class Recorder {
 public:
  Recorder() = default;
  // Starts recording from the current state (the zero of the paths).
  Recorder(const Simulation& sim, const Rig& rig, bool shear);

  // Closes a window of the inertial number (the speeds since the previous watch() or sample()).
  void watch(const Simulation& sim, const Rig& rig);
  // Closes a window too, then records every channel.
  void sample(const Simulation& sim, const Rig& rig);
  std::size_t samples() const { return time_.size(); }
  const std::vector<double>& normal_force() const { return normal_force_; }
  const std::vector<double>& inertial_number() const { return inertial_number_; }

  // The channels, with units from the schema; meta is the caller's.
  Recording recording() const;

  nlohmann::json save() const;
  static Recorder load(const nlohmann::json& j);

 private:
  template <class Self, class Fn>
  static void for_each_channel(Self& r, Fn fn);

  bool shear_ = false;
  double plate_zero_ = 0, lower_zero_ = 0;      // m, group displacements when recording began
  double last_time_ = 0, last_plate_ = 0, last_lower_ = 0;  // at the end of the last window
  double peak_inertial_ = 0;                                // over this interval's windows so far
  std::vector<double> time_, normal_force_, vertical_path_, shear_path_, shear_force_, plate_tilt_, yielding_ratio_,
      sliding_ratio_, mean_contact_force_, porosity_, inertial_number_;
};

}  // namespace ballast::dem
