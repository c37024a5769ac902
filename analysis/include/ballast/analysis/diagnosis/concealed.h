#pragma once
// Proof on concealed data (issue 11, item 6). The generator simulates a variant with one mechanism
// switched on, on specimens of its own seeds, under a load programme jittered per repeat as a manual
// operator would run it, adds sensor noise, and writes recordings in the results schema that name
// neither the mechanism nor its value (source "surrogate", no parameters, seed 0). The truth goes to
// a separate file that the diagnosis never reads; the scorer compares the diagnosis with it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/analysis/diagnosis/diagnose.h"

namespace ballast::analysis::diagnosis {

struct ConcealedCase {
  std::string name;                                   // e.g. "creep"
  std::string mechanism;                              // "" for the null case
  nlohmann::json parameters = nlohmann::json::object();  // as apply_mechanisms takes them
  std::string model;  // the study's model planted on and diagnosed from; "" for the benchmark's
};

struct ConcealmentNoise {
  std::vector<std::uint64_t> seeds = {101, 102, 103};  // specimens: the repeat scatter
  double force_noise = 1e-3;    // standard deviation, fraction of the top compression level
  double path_noise = 0.5e-6;   // m, standard deviation of the position sensors' mean; the four
                                // sensors, a third of the box's length off its centre, give the
                                // plate's tilt with it
  double level_jitter = 0.01;   // standard deviation of each level, fraction of it
  double hold_jitter = 0.1;     // holds last (1 +- this, uniform) times their nominal duration
  std::uint64_t noise_seed = 7;
};

// Writes <dir>/<ballast>-<kind>[-<load>kN]-<repeat>.h5 and <dir>/index.json; the truth to truth_file.
void make_concealed(VariantRunner& runner, const dem::ModelVariant& base, const ConcealedCase& c,
                    const ConcealmentNoise& noise, const std::vector<TestRequest>& tests,
                    const std::filesystem::path& dir, const std::filesystem::path& truth_file);

// Every .h5 recording in dir, in name order. Throws SchemaError naming a bad file.
std::vector<Recording> read_recordings(const std::filesystem::path& dir);

struct Score {
  bool null_case = false;
  bool ranked_first = false;                 // planted mechanism first and a finding (null: no finding)
  std::optional<double> parameter_error;     // |fitted - true| / true of the main parameter
  std::optional<double> error_reduction;     // 1 - Eq. 1 total after / before
  // The same above the floor (the Eq. 1 errors the true model leaves against the recordings: sensor
  // noise, the operator's jitter and the specimens' chaos, which no model removes), curve by curve:
  // 1 - sum max(after - floor, 0) / sum max(before - floor, 0), none where nothing is above it.
  std::optional<double> reducible_reduction;
  // First, within 25 %, and the Eq. 1 error reduced by half: of the reducible part where a floor is
  // known, else of the total. Null case: no finding.
  bool pass = false;
  std::string summary;
  nlohmann::json to_json() const;
};

// floor: the true model's Eq. 1 errors against the recordings, if known.
Score score(const Diagnosis& d, const nlohmann::json& truth, const std::optional<CurveErrors>& floor = std::nullopt);

}  // namespace ballast::analysis::diagnosis
