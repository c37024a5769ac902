// load-programme: the compression test's nominal load programme (the paper's Fig. 3) as a recording,
// in the experiment's time: the programme of protocols/test_plan.h followed by an ideal specimen.
#include <iostream>

#include <CLI/CLI.hpp>

#include "ballast/config.h"
#include "ballast/dem/protocols/test_plan.h"
#include "ballast/recording.h"
#include "ballast/version.h"

int main(int argc, char** argv) {
  CLI::App app{"Write the compression test's nominal load programme (Fig. 3) as a results-schema recording "
               "(time in the experiment's seconds, normal force)"};
  std::string config, profile, output;
  double interval = 2;
  app.add_option("-c,--config", config, "study configuration")->required()->check(CLI::ExistingFile);
  app.add_option("-p,--profile", profile, "profile of the configuration");
  app.add_option("-o,--output", output, "recording to write (.h5)")->required();
  app.add_option("--interval", interval, "sampling interval in experiment seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const ballast::Study study = ballast::load_study(config, profile);
    ballast::dem::TestPlan plan = ballast::dem::compression_plan(study);
    // Step in simulated time; an ideal specimen carries exactly the target, so ramps run at their rate.
    const double dt = interval / plan.rate_scale / 100;
    std::vector<double> time, force;
    double t = 0, next_sample = 0;
    while (!plan.plate.finished()) {
      if (t >= next_sample) {
        time.push_back(t * plan.rate_scale);
        force.push_back(plan.plate.target());
        next_sample += interval / plan.rate_scale;
      }
      plan.plate.advance(plan.plate.target(), dt);
      t += dt;
    }
    time.push_back(t * plan.rate_scale);
    force.push_back(plan.plate.target());
    ballast::Recording r;
    r.meta.source = ballast::Source::simulation;
    r.meta.test_kind = ballast::TestKind::compression;
    r.meta.parameters = {{"programme", plan.plate.describe()}, {"profile", profile}};
    r.meta.code_version = ballast::code_version();
    r.meta.note = "nominal load programme from the configuration, not a measurement";
    r.set(ballast::channel::time, "s", time);
    r.set(ballast::channel::normal_force, "N", force);
    ballast::write_hdf5(r, output);
  } catch (const std::exception& e) {
    std::cerr << "load-programme: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
