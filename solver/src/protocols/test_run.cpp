#include "ballast/dem/protocols/test_run.h"

#include <algorithm>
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

std::uint64_t steps_until(double time, double dt) {
  return static_cast<std::uint64_t>(std::ceil(time / dt - 1e-9));
}

class TestRun {
 public:
  TestRun(Simulation sim, const Rig& rig, const TestPlan& plan, std::optional<Recorder> recorder)
      : sim_(std::move(sim)), rig_(rig), plan_(plan), steps_(step_plan(plan, sim_.time_step())),
        recorder_(std::move(recorder)) {
    sim_.set_driver(rig_.plate, std::make_shared<ForceServo>(-Vec3::UnitZ(),
                                                            std::make_shared<LoadSchedule>(plan_.plate), plan_.servo));
    if (plan_.shear) sim_.set_driver(rig_.lower, std::make_shared<RampedVelocity>(*plan_.shear));
  }

  Recording run(const RunControl& control) {
    using clock = std::chrono::steady_clock;
    const auto started = clock::now();
    const std::uint64_t first_step = sim_.step_count();
    auto last_report = started;
    while (sim_.step_count() < steps_.end) {
      if (!recorder_ && sim_.step_count() >= steps_.record_from) {
        recorder_.emplace(sim_, rig_, plan_.kind == TestKind::shear);
        sample(control);
      }
      sim_.step();
      const std::uint64_t step = sim_.step_count();
      if (recorder_ && (step - steps_.record_from) % steps_.sample_every == 0) sample(control);
      if (!control.checkpoint.empty() && control.checkpoint_every > 0 && step % control.checkpoint_every == 0 &&
          step < steps_.end)
        save(control.checkpoint);
      if (control.progress && (step & 255) == 0) {
        const auto now = clock::now();
        if (std::chrono::duration<double>(now - last_report).count() >= control.progress_interval) {
          last_report = now;
          control.progress(progress(std::chrono::duration<double>(now - started).count(), step - first_step));
        }
      }
    }
    if (!recorder_) {
      recorder_.emplace(sim_, rig_, plan_.kind == TestKind::shear);
      sample(control);
    } else if ((steps_.end - steps_.record_from) % steps_.sample_every != 0) {
      sample(control);  // the last state, when it is not a regular sample already
    }
    if (control.progress)
      control.progress(progress(std::chrono::duration<double>(clock::now() - started).count(),
                                sim_.step_count() - first_step));
    return recorder_->recording();
  }

  void save(const std::filesystem::path& path) const {
    const nlohmann::json user = {{"protocol", plan_.to_json()},
                                 {"rig", rig_.to_json()},
                                 {"recorder", recorder_ ? recorder_->save() : nlohmann::json()}};
    write_atomically(path, [&](const std::filesystem::path& tmp) { sim_.save_snapshot(tmp, user); });
  }

 private:
  void sample(const RunControl& control) {
    recorder_->sample(sim_, rig_);
    const double force = recorder_->normal_force().back();
    if (!std::isfinite(force)) throw std::runtime_error("test stopped: the plate force is not finite at t = " +
                                                        std::to_string(sim_.time()) + " s");
    const Escape e = worst_escape(sim_, rig_);
    if (e.distance > 0) {
      std::ostringstream msg;
      msg << "test stopped: sphere " << e.sphere << " left the box by " << e.distance * 1e3 << " mm at t = "
          << sim_.time() << " s";
      throw std::runtime_error(msg.str());
    }
    if (control.on_sample) control.on_sample(sim_, rig_);
  }

  Progress progress(double elapsed, std::uint64_t steps_done) const {
    Progress p;
    p.time = sim_.time();
    p.end = plan_.end;
    p.steps = sim_.step_count();
    p.end_steps = steps_.end;
    p.elapsed = elapsed;
    p.steps_per_second = elapsed > 0 ? static_cast<double>(steps_done) / elapsed : 0.0;
    p.eta = p.steps_per_second > 0 ? static_cast<double>(p.end_steps - p.steps) / p.steps_per_second : 0.0;
    return p;
  }

  Simulation sim_;
  Rig rig_;
  TestPlan plan_;
  StepPlan steps_;
  std::optional<Recorder> recorder_;
};

}  // namespace

StepPlan step_plan(const TestPlan& plan, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("test plan: the time step must be > 0");
  StepPlan s;
  s.record_from = steps_until(plan.record_from, dt);
  s.sample_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(plan.sample_interval / dt)));
  s.end = std::max(steps_until(plan.end, dt), s.record_from);
  return s;
}

Recording run_test(RiggedTest test, const TestPlan& plan, const RunControl& control) {
  return TestRun(std::move(test.sim), test.rig, plan, std::nullopt).run(control);
}

Recording resume_test(const std::filesystem::path& checkpoint, const TestPlan& plan, const RunControl& control) {
  nlohmann::json user;
  Simulation sim = Simulation::load_snapshot(checkpoint, &user);
  if (!user.contains("protocol") || user["protocol"] != plan.to_json())
    throw std::invalid_argument(checkpoint.string() +
                                ": the checkpoint was written for another test plan (delete it to start afresh)");
  std::optional<Recorder> recorder;
  if (!user.at("recorder").is_null()) recorder = Recorder::load(user["recorder"]);
  return TestRun(std::move(sim), Rig::from_json(user.at("rig")), plan, std::move(recorder)).run(control);
}

}  // namespace ballast::dem
