// run-protocol: one compression or direct shear test (the paper's Sect. 2.1 / 2.2) on a specimen
// snapshot, written as a results-schema recording. A killed run resumes from its checkpoint when
// started again with the same arguments.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "ballast/atomic_file.h"
#include "ballast/config.h"
#include "ballast/dem/protocols/test_run.h"
#include "ballast/dem/specimen/make_specimen.h"
#include "ballast/recording.h"
#include "ballast/version.h"

namespace {

using namespace ballast;
using namespace ballast::dem;

std::string duration(double seconds) {
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else if (s >= 60) std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(text, sizeof text, "%lds", s);
  return text;
}

std::function<void(const Progress&)> progress_line(const std::string& label) {
  const bool terminal = isatty(fileno(stderr));
  return [label, terminal](const Progress& p) {
    std::fprintf(stderr, "%s[%s] %-9s t = %.4f s, %.4f s to go, %llu steps, %.0f steps/s, ETA %s%s", terminal ? "\r" : "",
                 label.c_str(), p.phase, p.time, p.remaining, static_cast<unsigned long long>(p.steps),
                 p.steps_per_second, duration(p.eta).c_str(), terminal ? "   " : "\n");
    std::fflush(stderr);
  };
}

nlohmann::json parse_json(const std::string& text, const std::string& option) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(option + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run a compression or direct shear test (paper Sect. 2) on a specimen snapshot and write the "
               "recording (results schema, HDF5). Programmes, time scaling and the servo come from the "
               "configuration; a checkpoint is written as it runs and a rerun with the same arguments resumes it."};
  std::string config, profile, specimen_path, material_json, law, law_options_json = "{}", test, load_text, ballast_name,
      output, checkpoint, final_state;
  std::uint64_t checkpoint_every = 50000;
  int repeat = 0;
  double progress_interval = 5;
  app.add_option("-c,--config", config, "study configuration (config/paper.json)")->required()->check(CLI::ExistingFile);
  app.add_option("-p,--profile", profile, "profile of the configuration (full, quick)");
  app.add_option("-s,--specimen", specimen_path, "specimen snapshot (make-specimen)")->required()->check(CLI::ExistingFile);
  app.add_option("-m,--material", material_json,
                 "ballast material as a JSON object like the configuration's materials entries, e.g. "
                 "'{\"young\": \"60 GPa\", \"poisson\": 0.2, \"friction\": 0.45, \"density\": \"2822.2 kg/m3\", "
                 "\"sigma_max\": \"600 MPa\", \"beta\": 0.0154}'")
      ->required();
  app.add_option("-l,--law", law, "contact law (cdm, hertz_mindlin)")->required();
  app.add_option("--law-options", law_options_json, "the law's options as a JSON object")->capture_default_str();
  app.add_option("-t,--test", test, "compression or shear")->required()->check(CLI::IsMember({"compression", "shear"}));
  app.add_option("-n,--normal-load", load_text, "shear tests: the normal load, e.g. 10kN");
  app.add_option("-b,--ballast", ballast_name,
                 "ballast name for the recording (default: the ballast of the specimen's model in the configuration)");
  app.add_option("-r,--repeat", repeat, "repeat number for the recording")->capture_default_str();
  app.add_option("-o,--out", output, "recording to write (.h5)")->required();
  app.add_option("--checkpoint", checkpoint, "checkpoint snapshot (default: <out>.checkpoint)");
  app.add_option("--checkpoint-every", checkpoint_every, "steps between checkpoints (0: none)")->capture_default_str();
  app.add_option("--final-state", final_state, "also write the final state as a snapshot here");
  app.add_option("--progress-every", progress_interval, "seconds between progress lines")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    const Study study = load_study(config, profile);
    const nlohmann::json material_doc = parse_json(material_json, "--material");
    const nlohmann::json law_options = parse_json(law_options_json, "--law-options");

    // A specimen from make-specimen carries what it is; any other snapshot of clumps in a box will do
    // when --ballast names the ballast.
    nlohmann::json user;
    const dem::Simulation specimen = dem::Simulation::load_snapshot(specimen_path, &user);
    const std::optional<SpecimenInfo> info =
        user.contains("specimen") ? std::optional(SpecimenInfo::from_json(user["specimen"])) : std::nullopt;
    if (ballast_name.empty()) {
      if (!info) throw ConfigError(specimen_path + ": not a specimen from make-specimen; give the ballast with --ballast");
      const auto model = study.models.find(info->model);
      if (model == study.models.end())
        throw ConfigError(specimen_path + ": its model '" + info->model + "' is not in " + config +
                          "; give the ballast name with --ballast");
      ballast_name = model->second.ballast;
    }
    const Material material = parse_material(material_doc, "--material", "", ballast_name);

    TestPlan plan;
    if (test == "compression") {
      if (!load_text.empty()) throw ConfigError("--normal-load: only shear tests take a normal load");
      plan = compression_plan(study);
    } else {
      if (load_text.empty()) throw ConfigError("--normal-load: a shear test needs one (e.g. 10kN)");
      plan = shear_plan(study, parse_quantity(load_text, "force", "--normal-load"));
    }

    if (checkpoint.empty()) checkpoint = output + ".checkpoint";
    RunControl control;
    control.checkpoint = checkpoint;
    control.checkpoint_every = checkpoint_every;
    control.progress_interval = progress_interval;
    char label[64];
    std::snprintf(label, sizeof label, "%s%s", test.c_str(),
                  plan.kind == TestKind::shear ? (" " + std::to_string(std::lround(plan.normal_load)) + " N").c_str() : "");
    control.progress = progress_line(label);

    TestResult result = [&] {
      if (std::filesystem::exists(checkpoint)) {
        std::fprintf(stderr, "resuming from %s\n", checkpoint.c_str());
        return resume_test(checkpoint, plan, control);
      }
      return run_test(rig_test(specimen, rig_setup(study, material, law, law_options)), plan, control);
    }();
    if (isatty(fileno(stderr))) std::fprintf(stderr, "\n");

    Recording& rec = result.recording;
    rec.meta.source = Source::simulation;
    rec.meta.ballast = ballast_name;
    rec.meta.test_kind = plan.kind;
    rec.meta.normal_load = plan.normal_load;
    rec.meta.repeat = repeat;
    rec.meta.seed = info ? info->seed : 0;
    rec.meta.parameters = {{"material", material_doc},
                           {"law", law},
                           {"law_options", law_options},
                           {"protocol", plan.to_json()},
                           {"time_step", result.final_state.time_step()},
                           {"steps", result.final_state.step_count()},
                           {"specimen", info ? info->to_json() : nlohmann::json(specimen_path)},
                           {"config", config},
                           {"profile", profile}};
    rec.meta.code_version = code_version();
    rec.meta.note = "simulated " + test + " test; time is simulated time (experiment time / " +
                    std::to_string(plan.rate_scale) + ")";
    write_hdf5(rec, output);
    if (!final_state.empty())
      write_atomically(final_state, [&](const std::filesystem::path& tmp) {
        result.final_state.save_snapshot(tmp, {{"test", rec.meta.parameters}});
      });
    std::filesystem::remove(checkpoint);
  } catch (const std::exception& e) {
    std::cerr << "run-protocol: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
