#pragma once
// The surrogate set, generated once per test program into a temporary directory and parsed back
// through the manifest, as the pipeline does.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ballast/config.h"
#include "ballast/data/surrogate.h"
#include "ballast/recording.h"

namespace ballast::data::testing {

struct SurrogateSet {
  std::filesystem::path dir;
  SurrogateRequest request;
  Manifest manifest;
  std::vector<Recording> recordings;

  std::vector<const Recording*> select(const std::string& ballast, TestKind kind, double normal_load = 0) const;
};

SurrogateRequest paper_request(std::uint64_t seed);  // config/paper.json + data/surrogate-targets.json
const SurrogateSet& paper_surrogate_set();           // seed of config/paper.json, generated once

}  // namespace ballast::data::testing
