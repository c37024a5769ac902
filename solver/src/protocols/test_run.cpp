#include "ballast/dem/protocols/test_run.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "ballast/atomic_file.h"
#include "ballast/dem/control/force_servo.h"
#include "ballast/dem/control/ramped_velocity.h"
#include "ballast/dem/protocols/recorder.h"

namespace ballast::dem {

namespace {

// Where a run stands beyond what the engine's snapshot holds.
struct RunState {
  bool shearing = false;
  double shear_start = 0;              // s
  std::uint64_t record_from = 0;       // step of the first sample
  std::uint64_t end_step = 0;          // shear tests, once shearing
  std::uint64_t last_sample = 0;       // step of the latest sample
  bool recording = false;

  nlohmann::json to_json() const {
    return {{"shearing", shearing}, {"shear_start", shear_start}, {"record_from", record_from},
            {"end_step", end_step}, {"last_sample", last_sample}, {"recording", recording}};
  }
  static RunState from_json(const nlohmann::json& j) {
    RunState s;
    s.shearing = j.at("shearing").get<bool>();
    s.shear_start = j.at("shear_start").get<double>();
    s.record_from = j.at("record_from").get<std::uint64_t>();
    s.end_step = j.at("end_step").get<std::uint64_t>();
    s.last_sample = j.at("last_sample").get<std::uint64_t>();
    s.recording = j.at("recording").get<bool>();
    return s;
  }
};

class TestRun {
 public:
  TestRun(Simulation sim, const Rig& rig, const TestPlan& plan, const RunState& state, std::optional<Recorder> recorder)
      : sim_(std::move(sim)), rig_(rig), plan_(plan), state_(state), recorder_(std::move(recorder)) {
    sample_every_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(plan_.sample_interval / sim_.time_step())));
    watch_every_ = std::max<std::uint64_t>(1, sample_every_ / inertial_windows_per_sample);
    const SpecimenScale scale{rig_.plate_area(), rig_.plate_start, rig_.particle_size, rig_.particle_density};
    servo_ = std::make_shared<ForceServo>(-Vec3::UnitZ(), std::make_shared<LoadProgramme>(plan_.plate), plan_.servo, scale);
    sim_.set_driver(rig_.plate, servo_);
    if (state_.shearing) sim_.set_driver(rig_.lower, std::make_shared<RampedVelocity>(shear_profile()));
  }

  TestResult run(const RunControl& control) {
    using clock = std::chrono::steady_clock;
    const auto started = clock::now();
    const std::uint64_t first_step = sim_.step_count();
    auto last_report = started;
    auto report = [&](clock::time_point now) {
      last_report = now;
      control.progress(progress(std::chrono::duration<double>(now - started).count(), sim_.step_count() - first_step));
    };
    while (true) {
      if (!state_.recording && recording_starts()) {
        state_.recording = true;
        state_.record_from = sim_.step_count();
        recorder_.emplace(sim_, rig_, plan_.kind == TestKind::shear);
        sample(control);
      }
      if (done()) break;
      sim_.step();
      const std::uint64_t step = sim_.step_count();
      if (state_.recording) {
        if ((step - state_.record_from) % sample_every_ == 0)
          sample(control);
        else if ((step - state_.record_from) % watch_every_ == 0)
          recorder_->watch(sim_, rig_);
      } else if (step % sample_every_ == 0) {
        // A shear test's consolidation records nothing, but its specimen can fail as well; unwatched,
        // a servo waiting for a load that escaped spheres no longer carry ran on for 40 minutes.
        stop_if_failed();
      }
      if (plan_.shear && !state_.shearing && servo_->programme().finished()) start_shearing();
      if (!control.checkpoint.empty() && control.checkpoint_every > 0 && step % control.checkpoint_every == 0)
        save(control.checkpoint);
      if (control.progress && (step & 255) == 0) {
        const auto now = clock::now();
        if (std::chrono::duration<double>(now - last_report).count() >= control.progress_interval) report(now);
      }
    }
    if (state_.last_sample != sim_.step_count()) sample(control);
    if (control.progress) report(clock::now());
    return {recorder_->recording(), std::move(sim_)};
  }

  void save(const std::filesystem::path& path) const {
    const nlohmann::json user = {{"protocol", plan_.to_json()},
                                 {"rig", rig_.to_json()},
                                 {"run", state_.to_json()},
                                 {"recorder", recorder_ ? recorder_->save() : nlohmann::json()}};
    write_atomically(path, [&](const std::filesystem::path& tmp) { sim_.save_snapshot(tmp, user); });
  }

 private:
  bool recording_starts() const { return plan_.kind == TestKind::compression || state_.shearing; }

  bool done() const {
    if (plan_.kind == TestKind::compression) return servo_->programme().finished();
    return state_.shearing && sim_.step_count() >= state_.end_step;
  }

  VelocityRamp shear_profile() const {
    return VelocityRamp::covering(Vec3::UnitX(), plan_.shear->path, plan_.shear->speed, state_.shear_start,
                                  plan_.shear->ramp);
  }

  void start_shearing() {
    state_.shearing = true;
    state_.shear_start = sim_.time();
    const VelocityRamp profile = shear_profile();
    state_.end_step = sim_.step_count() + static_cast<std::uint64_t>(std::ceil((profile.stop - profile.start) / sim_.time_step()));
    sim_.set_driver(rig_.lower, std::make_shared<RampedVelocity>(profile));
  }

  void sample(const RunControl& control) {
    recorder_->sample(sim_, rig_);
    state_.last_sample = sim_.step_count();
    stop_if_failed();
    if (control.on_sample) control.on_sample(sim_, rig_);
  }

  void stop_if_failed() const {
    if (!std::isfinite(sim_.wall_group(rig_.plate).force.z()))
      throw TestStopped("test stopped: the plate force is not finite at t = " + std::to_string(sim_.time()) + " s");
    const Escape e = worst_escape(sim_, rig_);
    if (e.distance > 0) {
      std::ostringstream msg;
      msg << "test stopped: sphere " << e.sphere << " left the box by " << e.distance * 1e3 << " mm at t = "
          << sim_.time() << " s";
      throw TestStopped(msg.str());
    }
  }

  Progress progress(double elapsed, std::uint64_t steps_done) const {
    Progress p;
    p.phase = state_.shearing ? "shearing" : "loading";
    p.time = sim_.time();
    if (state_.shearing) {
      p.remaining = static_cast<double>(state_.end_step - std::min(state_.end_step, sim_.step_count())) * sim_.time_step();
    } else {
      p.remaining = servo_->programme().remaining_time();
      if (plan_.shear) p.remaining += plan_.shear->ramp / 2 + plan_.shear->path / plan_.shear->speed;
    }
    p.steps = sim_.step_count();
    p.elapsed = elapsed;
    p.steps_per_second = elapsed > 0 ? static_cast<double>(steps_done) / elapsed : 0.0;
    p.eta = p.steps_per_second > 0 ? p.remaining / sim_.time_step() / p.steps_per_second : 0.0;
    return p;
  }

  Simulation sim_;
  Rig rig_;
  TestPlan plan_;
  RunState state_;
  std::optional<Recorder> recorder_;
  std::uint64_t sample_every_ = 1, watch_every_ = 1;
  std::shared_ptr<ForceServo> servo_;
};

}  // namespace

TestResult run_test(RiggedTest test, const TestPlan& plan, const RunControl& control) {
  return TestRun(std::move(test.sim), test.rig, plan, RunState{}, std::nullopt).run(control);
}

TestResult resume_test(const std::filesystem::path& checkpoint, const TestPlan& plan, const RunControl& control) {
  nlohmann::json user;
  Simulation sim = Simulation::load_snapshot(checkpoint, &user);
  if (!user.contains("protocol") || user["protocol"] != plan.to_json())
    throw std::invalid_argument(checkpoint.string() +
                                ": the checkpoint was written for another test plan (delete it to start afresh)");
  std::optional<Recorder> recorder;
  if (!user.at("recorder").is_null()) recorder = Recorder::load(user["recorder"]);
  return TestRun(std::move(sim), Rig::from_json(user.at("rig")), plan, RunState::from_json(user.at("run")),
                 std::move(recorder))
      .run(control);
}

}  // namespace ballast::dem
