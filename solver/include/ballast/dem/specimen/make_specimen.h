#pragma once
// A specimen made as in the paper's Sect. 3.3: the clump count from the mass, a loose cloud over the
// box floor, settling, cyclic pre-compaction; saved as the engine's snapshot with what it is.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/config.h"
#include "ballast/dem/geometry/specimen_cloud.h"
#include "ballast/dem/simulation.h"
#include "ballast/dem/specimen/phase_progress.h"
#include "ballast/dem/specimen/specimen_box.h"

namespace ballast::dem {

struct SpecimenSettings {
  std::string model;                 // the study's model name, for the record
  std::vector<Sphere> clump;
  Material ballast, box;
  std::string law;
  nlohmann::json law_options = nlohmann::json::object();
  SpecimenRecipe recipe;
  double time_step_safety = 0.5;     // of the Rayleigh step
  double density_scale = 1;          // densities x this, gravity / this (static weights unchanged)
  double gravity = 9.81;             // m/s2, before density scaling
  std::uint64_t seed = 1;              // of the cloud
  double settle_energy_ratio = 1e-4;  // see SettleSettings::energy_ratio
};

// The study's recipe for one of its models (throws ConfigError for an unknown model).
SpecimenSettings specimen_settings(const Study& study, const std::string& model, std::uint64_t seed);

struct SpecimenInfo {
  std::string model, material, law;
  std::uint64_t seed = 0;
  int clumps = 0;
  double solid_volume = 0;               // m3
  double porosity = 0;                   // after the last pre-compaction cycle
  double target_porosity = 0;
  bool reached_target = false;
  std::vector<double> cycle_porosity;    // after each cycle
  double height = 0;                     // m, plate height at the last lift-off
  bool settled = false;
  double settling_time = 0;              // s, simulated
  double precompaction_time = 0;         // s, simulated
  std::uint64_t steps = 0;
  double time_step = 0;                  // s
  double wall_time = 0;                  // s, to make it
  double cpu_time = 0;                   // s of processor time, all threads (fairer on a shared machine)
  std::string code_version;

  nlohmann::json to_json() const;
  static SpecimenInfo from_json(const nlohmann::json& j);  // throws nlohmann::json::exception
};

struct Specimen {
  Simulation sim;
  SpecimenBox box;
  SpecimenInfo info;
};

// Settles and compacts a cloud made by specimen_cloud (geometry library) from the same settings.
// Throws std::invalid_argument for an unusable recipe and std::runtime_error when pre-compaction
// cannot complete a cycle.
Specimen make_specimen(const SpecimenSettings& settings, const SpecimenCloud& cloud,
                       const ProgressFn& progress = {});

// The snapshot's user data holds {"specimen": info}; the engine writes it atomically.
void save_specimen(const Specimen& specimen, const std::filesystem::path& path);
SpecimenInfo read_specimen_info(const std::filesystem::path& path, Simulation* sim = nullptr);

}  // namespace ballast::dem
