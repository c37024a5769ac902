#pragma once
// A scenario file for dem-run: materials, law, bodies, walls, settings, how long to run and what to
// write. Quantities are SI numbers or strings with units as in config/paper.json; relative paths
// are relative to the scenario file. The format is described in solver/README.md.
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "ballast/dem/simulation.h"

namespace ballast::dem {

struct OutputPlan {
  std::filesystem::path recording;    // time series (results schema, HDF5); empty: none
  double record_every = 0;            // s; 0: every step
  std::filesystem::path snapshot;     // state at the end and at each checkpoint; empty: none
  double checkpoint_every = 0;        // s; 0: only at the end
  std::filesystem::path vtk_directory;  // empty: no VTK
  double vtk_every = 0;               // s
  std::string vtk_prefix = "dem";
};

struct Scenario {
  Simulation simulation;
  double end_time = 0;  // s, simulated time at which the run stops
  OutputPlan output;
  nlohmann::json source;  // the file's JSON, recorded with the results
};

// Throws ConfigError naming the file and the JSON path of the first problem.
Scenario load_scenario(const std::filesystem::path& file);
Scenario parse_scenario(const nlohmann::json& doc, const std::filesystem::path& file);

}  // namespace ballast::dem
