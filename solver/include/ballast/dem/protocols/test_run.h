#pragma once
// Runs a test plan on a rigged specimen: the plate under the force servo and its load programme;
// for a shear test, once the programme is done, the lower frame on its velocity ramp. A sample is
// taken every sample_interval (rounded to whole steps) from the start of recording, and the last
// state is always sampled; a checkpoint is written every checkpoint_every steps. Every decision
// depends only on the simulation's state and step counter, so a run resumed from a checkpoint takes
// the same steps, samples and checkpoints as one that never stopped, and (the engine's snapshots
// being bit for bit) ends with the same recording.
// A sphere centre found outside the box at a sample, or a plate force that is not finite, stops the
// run with TestStopped naming it; a shear test's consolidation, which records nothing, is checked at
// the same interval.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "ballast/dem/protocols/test_plan.h"
#include "ballast/dem/protocols/test_rig.h"
#include "ballast/recording.h"

namespace ballast::dem {

// The specimen's physics ended the run (not a bad input): a caller that explores variants, such as
// the diagnosis, can count the variant as failed and go on.
struct TestStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Progress {
  const char* phase = "";                   // "loading", "shearing"
  double time = 0;                          // s, simulated so far
  double remaining = 0;                     // s, simulated, nominal (the programme may wait longer)
  std::uint64_t steps = 0;
  double elapsed = 0;                       // s of wall time since this process started the run
  double steps_per_second = 0;              // over `elapsed`
  double eta = 0;                           // s of wall time for `remaining` at that rate
};

struct RunControl {
  std::filesystem::path checkpoint;         // empty: no checkpoints
  std::uint64_t checkpoint_every = 0;       // steps; 0: no checkpoints
  std::function<void(const Progress&)> progress;
  double progress_interval = 1.0;           // s of wall time between progress calls
  // After every sample; tests watch the run through it.
  std::function<void(const Simulation&, const Rig&)> on_sample;
};

struct TestResult {
  Recording recording;   // channels only; meta is the caller's
  Simulation final_state;
};

TestResult run_test(RiggedTest test, const TestPlan& plan, const RunControl& control);
// Continues from a checkpoint that run_test (or resume_test) wrote; throws std::invalid_argument when
// it was written under another plan.
TestResult resume_test(const std::filesystem::path& checkpoint, const TestPlan& plan, const RunControl& control);

}  // namespace ballast::dem
