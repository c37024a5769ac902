// make-specimen: one specimen of the study, made as in the paper's Sect. 3.3, saved as a snapshot.
//   make-specimen --config config/paper.json --profile quick --model calcite --repeat 0 -o calcite-0.h5
#include <chrono>
#include <cstdint>
#include <exception>
#include <iomanip>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "ballast/config.h"
#include "ballast/dem/geometry/specimen_cloud.h"
#include "ballast/dem/specimen/make_specimen.h"

namespace {

using Clock = std::chrono::steady_clock;

// One line every few seconds: phase, simulated time, speed, and the phase's ETA from its own estimate.
class ProgressPrinter {
 public:
  void operator()(const ballast::dem::PhaseProgress& p) {
    const auto now = Clock::now();
    if (p.phase != phase_) {
      phase_ = p.phase;
      phase_start_ = now;
    } else if (now - last_ < std::chrono::seconds(3)) {
      return;
    }
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - phase_start_).count();
    std::cerr << std::fixed << std::setprecision(3) << p.phase << ": t = " << p.time << " s, " << p.steps
              << " steps (" << std::setprecision(0) << (elapsed > 0 ? p.steps / elapsed : 0.0) << "/s), "
              << p.status;
    if (p.done > 0.01 && p.done < 1) std::cerr << ", ETA " << elapsed * (1 - p.done) / p.done << " s";
    std::cerr << std::endl;
  }

 private:
  std::string phase_;
  Clock::time_point phase_start_, last_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Makes one specimen as in Suhr et al. (2018), Sect. 3.3: clump count from the mass, a loose "
               "cloud over the box, settling under gravity (lowered friction, numerical damping), cyclic "
               "pre-compaction to the target porosity. Writes the engine's snapshot with the porosity, "
               "clump count and seed in its metadata."};
  std::string config, profile, model, output;
  int repeat = 0;
  std::optional<std::uint64_t> seed;
  app.add_option("-c,--config", config, "study configuration (config/paper.json)")->required()->check(CLI::ExistingFile);
  app.add_option("-p,--profile", profile, "profile of the configuration (full, quick)");
  app.add_option("-m,--model", model, "model of the study whose material and contact law make the specimen")
      ->required();
  app.add_option("-r,--repeat", repeat, "repeat index; the seed is repeat + 1 unless --seed is given")
      ->check(CLI::NonNegativeNumber);
  app.add_option("-s,--seed", seed, "seed of the loose cloud");
  app.add_option("-o,--output", output, "snapshot to write (HDF5)")->required();
  CLI11_PARSE(app, argc, argv);

  try {
    const ballast::Study study = ballast::load_study(config, profile);
    const std::uint64_t cloud_seed = seed ? *seed : static_cast<std::uint64_t>(repeat) + 1;
    const ballast::dem::SpecimenSettings settings = ballast::dem::specimen_settings(study, model, cloud_seed);
    const ballast::dem::SpecimenCloud cloud =
        ballast::dem::specimen_cloud(settings.clump, settings.recipe, settings.ballast.density, cloud_seed);
    std::cerr << "make-specimen: " << cloud.count << " clumps of " << settings.ballast.name << ", seed "
              << cloud_seed << ", box " << settings.recipe.box.length << " x " << settings.recipe.box.width
              << " m, target porosity " << settings.recipe.target_porosity << std::endl;
    ProgressPrinter printer;
    const ballast::dem::Specimen specimen =
        ballast::dem::make_specimen(settings, cloud, [&](const auto& p) { printer(p); });
    ballast::dem::save_specimen(specimen, output);
    const auto& info = specimen.info;
    std::cout << std::setprecision(4) << "specimen " << output << ": " << info.clumps << " clumps, seed "
              << info.seed << ", porosity " << info.porosity << " (target " << info.target_porosity << ", "
              << (info.reached_target ? "reached" : "not reached") << " after " << info.cycle_porosity.size()
              << " cycles), height " << info.height * 1e3 << " mm, " << (info.settled ? "settled" : "NOT settled")
              << " in " << info.settling_time << " s simulated, " << info.steps << " steps, wall time "
              << std::setprecision(1) << std::fixed << info.wall_time << " s (processor " << info.cpu_time << " s)"
              << std::endl;
    return 0;
  } catch (const ballast::dem::TemplateError& e) {
    std::cerr << "make-specimen: " << config << ": /clump/spheres: " << e.what() << std::endl;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "make-specimen: " << e.what() << std::endl;
    return 1;
  }
}
