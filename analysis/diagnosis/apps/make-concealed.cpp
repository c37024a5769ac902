// Concealed recordings for a blind test of the diagnosis: a model with one mechanism switched on
// (or none), on specimens of their own seeds, with jittered load programmes and sensor noise, in the
// results schema; the truth goes to a separate file.
#include <cstdio>
#include <fstream>

#include <CLI/CLI.hpp>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "noise_options.h"
#include "study_options.h"

using namespace ballast;
using namespace ballast::analysis::diagnosis;

int main(int argc, char** argv) {
  CLI::App app{"Make concealed recordings with a hidden mechanism (issue 11, item 6)."};
  std::string model = "calcite_cdm", mechanism, params = "{}";
  StudyOptions study_options;
  std::string out, truth, cache, tests = "compression";
  std::vector<std::uint64_t> seeds = {101, 102, 103};
  ConcealmentNoise noise;
  study_options.add_to(app);
  app.add_option("--model", model, "the study's model to plant in")->capture_default_str();
  app.add_option("--mechanism", mechanism, "mechanism to plant (none: the null case)");
  app.add_option("--parameters", params, "its parameters as JSON, e.g. '{\"creep_time\": \"0.5 s\"}'")->capture_default_str();
  app.add_option("--tests", tests, "compression | all")->capture_default_str();
  app.add_option("--seeds", seeds, "specimen seeds (repeat scatter)")->capture_default_str();
  add_noise_options(app, noise);
  app.add_option("--cache", cache, "simulation cache folder");
  app.add_option("--out", out, "folder for the recordings and index.json")->required();
  app.add_option("--truth", truth, "file for the hidden truth (keep it away from the diagnosis)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const Study study = study_options.load();
    noise.seeds = seeds;
    std::vector<TestRequest> requests = {{TestKind::compression, 0, 0}};
    if (tests == "all")
      for (double load : study.shear.normal_loads) requests.push_back({TestKind::shear, load, 0});
    else if (tests != "compression")
      throw ConfigError("--tests: expected compression or all, got '" + tests + "'");
    VariantRunner runner(study, model, cache);
    const ConcealedCase c{mechanism.empty() ? "null" : mechanism, mechanism, nlohmann::json::parse(params), ""};
    make_concealed(runner, model_variant(study, model), c, noise, requests, out, truth);
    std::printf("make-concealed: %d simulations, recordings in %s\n", runner.simulations(), out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make-concealed: error: %s\n", e.what());
    return 1;
  }
}
