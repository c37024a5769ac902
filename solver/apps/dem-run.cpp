// dem-run: runs a DEM scenario file (solver/README.md) and writes its time series, snapshot and
// VTK files, with a progress line. A run killed part-way resumes from its last checkpoint with
// --resume and ends with the same files as an uninterrupted run.
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <limits>

#include <CLI/CLI.hpp>

#include "ballast/dem/io/progress.h"
#include "ballast/dem/io/run_recorder.h"
#include "ballast/dem/io/scenario.h"
#include "ballast/dem/io/vtk.h"

namespace {

using ballast::ConfigError;
using namespace ballast::dem;

// When the next output of each kind is due, in simulated time; kept in checkpoints.
struct Schedule {
  double record = 0, vtk = 0, checkpoint = 0;
  std::size_t vtk_index = 0;
};

nlohmann::json to_json(const Schedule& s) {
  return {{"record", s.record}, {"vtk", s.vtk}, {"checkpoint", s.checkpoint}, {"vtk_index", s.vtk_index}};
}

int run(const std::filesystem::path& file, bool resume, bool quiet, double stop_at) {
  Scenario sc = load_scenario(file);
  const OutputPlan& out = sc.output;
  Simulation sim = std::move(sc.simulation);
  RunRecorder recorder;
  Schedule next{sim.time(), sim.time(), sim.time() + out.checkpoint_every, 0};
  if (resume && !out.snapshot.empty() && std::filesystem::exists(out.snapshot)) {
    nlohmann::json user;
    sim = Simulation::load_snapshot(out.snapshot, &user);
    if (user.value("scenario", nlohmann::json()) != sc.source)
      throw ConfigError(out.snapshot.string() + ": this checkpoint belongs to another scenario; remove it or drop --resume");
    if (user.value("finished", false)) {
      if (!quiet) std::fprintf(stderr, "dem-run: %s is already complete\n", out.snapshot.c_str());
      return 0;
    }
    recorder.load(user.at("recorder"));
    const auto& n = user.at("schedule");
    next = {n.at("record"), n.at("vtk"), n.at("checkpoint"), n.at("vtk_index")};
    if (!quiet) std::fprintf(stderr, "dem-run: resuming at t = %.6g s from %s\n", sim.time(), out.snapshot.c_str());
  }
  const auto checkpoint = [&](bool finished) {
    sim.save_snapshot(out.snapshot, {{"scenario", sc.source},
                                     {"recorder", recorder.save()},
                                     {"schedule", to_json(next)},
                                     {"finished", finished}});
  };
  const double half_step = 0.5 * sim.time_step();
  ProgressLine progress(sim.time(), sc.end_time, sim.spheres().size(), quiet);
  while (sim.time() < sc.end_time - half_step) {
    if (sim.time() >= stop_at - half_step) {
      if (out.snapshot.empty()) throw ConfigError("--stop-at needs output.snapshot in the scenario to resume from");
      checkpoint(false);
      progress.finish(sim.time(), sim.step_count());
      return 0;
    }
    if (!out.recording.empty() && sim.time() >= next.record - half_step) {
      recorder.record(sim);
      next.record += out.record_every;
    }
    if (!out.vtk_directory.empty() && sim.time() >= next.vtk - half_step) {
      write_vtk(sim, out.vtk_directory, out.vtk_prefix, next.vtk_index++);
      next.vtk += out.vtk_every;
    }
    if (!out.snapshot.empty() && out.checkpoint_every > 0 && sim.time() >= next.checkpoint - half_step) {
      next.checkpoint += out.checkpoint_every;
      checkpoint(false);
    }
    sim.step();
    progress.update(sim.time(), sim.step_count());
  }
  progress.finish(sim.time(), sim.step_count());
  if (!out.recording.empty()) {
    recorder.record(sim);
    write_hdf5(recorder.recording(sc.source, "dem-run " + file.string()), out.recording);
  }
  if (!out.vtk_directory.empty()) write_vtk(sim, out.vtk_directory, out.vtk_prefix, next.vtk_index++);
  if (!out.snapshot.empty()) checkpoint(true);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs a DEM scenario (JSON, see solver/README.md): rigid clumps of spheres, walls, one\n"
               "contact law; writes the time series (results schema), a snapshot and VTK files."};
  std::filesystem::path scenario;
  int threads = 0;
  bool resume = false, quiet = false;
  double stop_at = std::numeric_limits<double>::infinity();
  app.add_option("scenario", scenario, "scenario file (JSON)")->required()->check(CLI::ExistingFile);
  app.add_option("--threads", threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--resume", resume, "continue from the scenario's snapshot file if it exists");
  app.add_flag("-q,--quiet", quiet, "no progress line");
  app.add_option("--stop-at", stop_at, "stop at this simulated time (s) with a checkpoint, to go on with --resume");
  CLI11_PARSE(app, argc, argv);
  if (threads > 0) omp_set_num_threads(threads);
  try {
    return run(scenario, resume, quiet, stop_at);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem-run: %s\n", e.what());
    return 1;
  }
}
