#pragma once
// The study of the diagnosis's tests: the quick profile on the tiny 60 mm box of
// analysis/diagnosis/tiny-profile.json, where a compression test takes about two seconds.
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "ballast/analysis/diagnosis/diagnose.h"
#include "ballast/analysis/diagnosis/variant_runner.h"

namespace ballast::analysis::diagnosis {

inline nlohmann::json read_source_json(const std::string& relative) {
  const std::string path = std::string(BALLAST_SOURCE_DIR) + "/" + relative;
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return nlohmann::json::parse(in);
}

inline Study tiny_study() {
  return load_study_patched(std::string(BALLAST_SOURCE_DIR) + "/config/paper.json", "quick",
                            read_source_json("analysis/diagnosis/tiny-profile.json"));
}

// A diagnosis of the tiny study's CDM model, with a runner that caches nothing.
class TinyDiagnosis : public ::testing::Test {
 protected:
  Study study_ = tiny_study();
  dem::ModelVariant base_ = model_variant(study_, "calcite_cdm");
  VariantRunner runner_{study_, "calcite_cdm", ""};
  DiagnosisSettings settings_;
};

}  // namespace ballast::analysis::diagnosis
