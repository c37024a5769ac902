#pragma once
// The study's configuration (config/paper.json): materials (Table 1 and the HM comparison set),
// clump template, specimen recipe, load programmes, repeats and named profiles.
//
// Quantities are given either as SI numbers or as strings with a unit ("60 GPa", "7 mm", "3 kN",
// "1 mm/min", "2822.2 kg/m3"); the loader converts to SI and rejects a unit of the wrong kind.
// A profile is a JSON merge patch (RFC 7386) applied to the base before validation.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ballast {

// Thrown for every invalid configuration; what() names the file and the JSON path.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Material {
  std::string name;
  double young = 0;      // Pa
  double poisson = 0;    // 1
  double friction = 0;   // coefficient mu (not an angle)
  double density = 0;    // kg/m3
  // CDM parameters; absent for purely elastic materials (steel, the HM set).
  std::optional<double> sigma_max;  // Pa
  std::optional<double> beta;       // YADE's alphaFac = (1 - sin a)/sin a
  double c1 = 0;                    // stress-dependent friction, 1
  double c2 = 0;                    // 1/Pa
  bool operator==(const Material&) const = default;
};

struct Sphere {
  std::array<double, 3> centre{};  // m, in the template frame
  double radius = 0;               // m
  bool operator==(const Sphere&) const = default;
};

struct Box {
  double length = 0, width = 0, height = 0;  // m (x, y, z)
  double split_height = 0;                   // m, shear plane above the floor
  bool operator==(const Box&) const = default;
};

struct SpecimenRecipe {
  Box box;
  double mass = 0;                   // kg of ballast
  double target_porosity = 0;        // 1
  double settling_friction = 0;      // mu during settling
  double settling_damping = 0;       // non-viscous damping coefficient during settling
  double precompaction_speed = 0;    // m/s
  double precompaction_force = 0;    // N, upper force of a pre-compaction cycle
  int precompaction_max_cycles = 0;
  // mu of the ballast while the plate cycles; none: the ballast's own (the paper states a lowered
  // friction only for settling).
  std::optional<double> precompaction_friction;
  bool operator==(const SpecimenRecipe&) const = default;
};

struct CompressionProgramme {
  std::vector<double> levels;        // N
  int cycles = 0;
  double hold = 0;                   // s, a level's hold
  double long_hold = 0;              // s, the first cycle's levels and the top level
  double unload_level = 0;           // N, the force between cycles
  double unload_hold = 0;            // s, the hold at unload_level and after the final unloading
  double loading_rate = 0;           // N/s, of the experiment's ramps up
  double unloading_rate = 0;         // N/s, of its ramps down
  bool operator==(const CompressionProgramme&) const = default;
};

struct ShearProgramme {
  std::vector<double> normal_loads;  // N
  double path = 0;                   // m
  double speed = 0;                  // m/s
  double consolidation_hold = 0;     // s, under the normal load before shearing
  bool operator==(const ShearProgramme&) const = default;
};

// The loading plate's force servo (solver/include/ballast/dem/control/force_servo.h).
struct Servo {
  double gain = 0;                   // 1, share of the force error corrected per step
  double integral_gain = 0;          // 1, per step, on the summed error
  double max_speed = 0;              // m/s
  double max_inertial_number = 0;    // 1, the plate's speed is capped where the specimen's I reaches it
  bool operator==(const Servo&) const = default;
};

struct Simulation {
  double time_step_safety = 0;       // fraction of the Rayleigh step
  double loading_rate_scale = 0;     // simulated rates = experiment rates x this
  double density_scale = 1;          // YADE-style density scaling (1 = none)
  double recording_interval = 0;     // s of experiment time between samples (divided by the rate scale)
  double shear_ramp = 0;             // m, shear path over which the lower frame reaches its speed
  Servo servo;
  bool operator==(const Simulation&) const = default;
};

struct RecordingsSource {
  std::string source;                // "zenodo" | "surrogate" | "auto"
  std::string zenodo_base_url;
  long record = 0;
  double timeout = 0;                // s, for "auto": how long to try Zenodo before the surrogate
  std::uint64_t surrogate_seed = 0;
  bool operator==(const RecordingsSource&) const = default;
};

// One simulated model of the study: a material, the contact law it runs with, and the ballast whose
// recordings it is compared with (the HM comparison set runs on Calcite's recordings).
struct Model {
  std::string name;
  std::string material;
  std::string law;       // a registered contact-law name of the solver, e.g. "cdm", "hertz_mindlin"
  std::string ballast;
  bool operator==(const Model&) const = default;
};

// How a reduced-box profile's simulations are scaled before they are compared with full-scale
// recordings: forces by the area ratio, vertical paths by the height ratio, shear paths by the length
// ratio. All 1 at the paper's scale.
struct ComparisonScale {
  double force = 1, vertical = 1, horizontal = 1;
  bool operator==(const ComparisonScale&) const = default;
};

struct Study {
  std::filesystem::path file;
  std::string profile;
  std::map<std::string, Material> materials;   // keyed by name: calcite, kieselkalk, steel, calcite_hm
  std::vector<std::string> ballasts;           // which materials are ballast types of the study
  std::map<std::string, Model> models;         // keyed by model name
  std::string box_material;
  std::vector<Sphere> clump;
  SpecimenRecipe specimen;
  CompressionProgramme compression;
  ShearProgramme shear;
  Simulation simulation;
  RecordingsSource recordings;
  ComparisonScale comparison;
  int repeats = 0;                             // /workflow/repeats of the profile in use
  nlohmann::json resolved;                     // the base with the profile applied, units as written

  const Material& material(const std::string& name) const;  // throws ConfigError
};

// Loads and validates. profile "" means the base without a patch.
Study load_study(const std::filesystem::path& file, const std::string& profile = "");
Study parse_study(const nlohmann::json& doc, const std::string& source_name,
                  const std::string& profile = "");

// Validates one material object (used by programs that receive a material as a JSON parameter).
Material parse_material(const nlohmann::json& j, const std::string& source_name,
                        const std::string& json_path, const std::string& name);

// "60 GPa" -> 6e10 for dimension "pressure"; numbers pass through. Throws ConfigError.
double parse_quantity(const nlohmann::json& value, const std::string& dimension,
                      const std::string& where);

}  // namespace ballast
