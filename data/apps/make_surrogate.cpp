// Writes the surrogate recordings: constructed stand-ins for the Zenodo measurements.
#include <CLI/CLI.hpp>
#include <iostream>

#include "ballast/config.h"
#include "ballast/data/surrogate.h"
#include "ballast/version.h"

int main(int argc, char** argv) {
  CLI::App app{"Write the surrogate recordings (constructed, not measured) in the text dialect the "
               "parser reads, with their manifest. They reproduce the published B, settlement, "
               "friction and dilation angles; see data/README.md."};
  std::string config = "config/paper.json", targets = "data/surrogate-targets.json", out = "data/surrogate";
  std::uint64_t seed = 0;
  bool quiet = false;
  app.add_option("--config", config, "study configuration (the base programme is used, no profile)")->capture_default_str();
  app.add_option("--targets", targets, "published numbers to reproduce")->capture_default_str();
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_option("--seed", seed, "seed (default: recordings.surrogate_seed of the configuration)");
  app.add_flag("-q,--quiet", quiet, "no progress bar");
  CLI11_PARSE(app, argc, argv);
  try {
    const ballast::Study study = ballast::load_study(config);
    ballast::data::SurrogateRequest request;
    request.targets = ballast::data::load_targets(targets);
    request.compression = study.compression;
    request.shear = study.shear;
    request.seed = app.count("--seed") ? seed : study.recordings.surrogate_seed;
    request.code_version = ballast::code_version();
    const auto manifest = ballast::data::write_surrogate_set(request, out, quiet ? nullptr : &std::cerr);
    std::cerr << "make-surrogate: " << manifest.files.size() << " SURROGATE recordings (seed " << request.seed
              << ") and " << manifest.file.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "make-surrogate: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
