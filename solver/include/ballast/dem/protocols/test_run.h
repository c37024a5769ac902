#pragma once
// Runs a test plan on a rigged specimen: the plate under the force servo, the lower frame on its
// velocity ramp, a sample every sample_interval (rounded to whole steps), a checkpoint every
// checkpoint_every steps. Every decision is a function of the step counter, so a run resumed from
// a checkpoint takes the same steps, samples and checkpoints as one that never stopped, and with
// the engine's bit-for-bit snapshots it ends with the same recording.
// A sphere centre found outside the box at a sample stops the run with an error naming it.
#include <cstdint>
#include <filesystem>
#include <functional>

#include "ballast/dem/protocols/test_plan.h"
#include "ballast/dem/protocols/test_rig.h"
#include "ballast/recording.h"

namespace ballast::dem {

struct Progress {
  double time = 0, end = 0;                 // s, simulated
  std::uint64_t steps = 0, end_steps = 0;
  double elapsed = 0;                       // s of wall time since this process started the run
  double steps_per_second = 0;              // over `elapsed`
  double eta = 0;                           // s of wall time left at that rate
};

struct RunControl {
  std::filesystem::path checkpoint;         // empty: no checkpoints
  std::uint64_t checkpoint_every = 0;       // steps; 0: no checkpoints
  std::function<void(const Progress&)> progress;
  double progress_interval = 1.0;           // s of wall time between progress calls
  // After every sample; tests watch the run through it.
  std::function<void(const Simulation&, const Rig&)> on_sample;
};

// The channels of the finished test (Recorder's; meta left to the caller).
Recording run_test(RiggedTest test, const TestPlan& plan, const RunControl& control);
// Continues from a checkpoint that run_test (or resume_test) wrote; throws std::invalid_argument when
// it was written under another plan.
Recording resume_test(const std::filesystem::path& checkpoint, const TestPlan& plan, const RunControl& control);

// Steps of the plan at time step dt: when recording starts, how often it samples, when it ends.
struct StepPlan {
  std::uint64_t record_from = 0, sample_every = 1, end = 0;
};
StepPlan step_plan(const TestPlan& plan, double dt);

}  // namespace ballast::dem
