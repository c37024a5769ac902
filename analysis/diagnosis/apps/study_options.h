#pragma once
// The study's command-line options, the same in diagnose, make-concealed and blind-benchmark:
// the configuration, its profile and merge patches over the profile, applied in the order given
// (e.g. the tiny box, then denser specimens: --patch analysis/diagnosis/tiny-profile.json --patch
// analysis/diagnosis/dense-settling.json).
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "ballast/analysis/diagnosis/variant_runner.h"

struct StudyOptions {
  std::string config = "config/paper.json", profile;
  std::vector<std::string> patches;

  void add_to(CLI::App& app) {
    app.add_option("--config", config, "study configuration")->capture_default_str();
    app.add_option("--profile", profile, "profile of the study")->capture_default_str();
    app.add_option("--patch", patches,
                   "JSON merge patch over the profile (e.g. analysis/diagnosis/tiny-profile.json); repeated, "
                   "the patches apply in order");
  }

  // "" without patches, else " as A, then B patch it".
  std::string patched_as() const {
    if (patches.empty()) return "";
    std::string s = " as ";
    for (std::size_t k = 0; k < patches.size(); ++k) s += (k ? ", then " : "") + patches[k];
    return s + (patches.size() == 1 ? " patches it" : " patch it");
  }

  ballast::Study load() const {
    nlohmann::json patch = nlohmann::json::object();
    for (const std::string& file : patches) {
      std::ifstream in(file);
      if (!in) throw ballast::ConfigError(file + ": cannot open");
      try {
        patch.merge_patch(nlohmann::json::parse(in));
      } catch (const nlohmann::json::parse_error& e) {
        throw ballast::ConfigError(file + ": not JSON: " + e.what());
      }
    }
    return ballast::analysis::diagnosis::load_study_patched(config, profile, patch);
  }
};
