#pragma once
// Surrogate recordings: constructed stand-ins for the Zenodo measurements, built to reproduce the
// numbers the paper publishes (data/surrogate-targets.json) with the behaviour it describes
// (manual load control, initial path, flattening, settlement, contraction then dilation, tilt).
// data/README.md documents the construction; nothing here is measured.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ballast/config.h"
#include "ballast/data/manifest.h"
#include "ballast/data/surrogate_targets.h"

namespace ballast::data {

// Construction choices the paper does not give (all SI). Defaults are documented in data/README.md.
struct SurrogateKnobs {
  double fine_step = 0.1;                    // s, integration step of the load and path model
  double load_cell_noise = 30;               // N, standard deviation
  double sensor_noise_compression = 1e-6;    // m, per position sensor
  double sensor_noise_shear = 3e-6;          // m
  double shear_path_noise = 5e-6;            // m
  double level_deviation = 150;              // N, sd of a manually held level around its target
  double hold_relaxation = 100;              // N, force lost during a hold as the specimen creeps
  double hold_jitter = 6;                    // s, sd of a hold's length around its nominal value
  double reaction_delay = 15;                // s, the operator's delay before the next step, at most
  std::array<double, 2> loading_rate{250, 600};      // N/s, range of manual loading rates
  std::array<double, 2> unloading_rate{800, 1500};   // N/s
  double unload_hold_jitter = 10;            // s, +- around the programme's unload_hold
  double initial_idle_max = 40;              // s, recording before the operator starts loading
  std::array<double, 2> initial_path{0.1e-3, 0.75e-3};   // m, below 15 kN; with the elastic part < 1 mm
  double initial_path_force = 0.15;          // fraction of the first level over which it mostly happens
  double initial_path_creep = 0.2;           // fraction of it that creeps during the first hold
  double flattening_start = 0.87;            // fraction of the top level where the curve flattens
  double flattening_gain = 1.5;              // extra compliance at the top level (x 1/B)
  double settlement_spread = 0.2;            // +- fraction of the per-cycle settlement between tests
  // Creep only at the top level: holds between 15 and 25 kN stay creep-free, so that B measured there
  // is the constructed stiffness.
  double top_creep_share = 0.4;              // share of the settlement that creeps at the top level
  double tilt_per_path = 0.5;                // rad/m, compression plate tilt growth (at most)
  double friction_spread = 0.05;             // +- fraction of tan(phi) between repeats
  double dilation_spread = 0.10;             // +- fraction of tan(psi) between repeats
  double shear_force_noise = 0.02;           // fraction of the force, Ornstein-Uhlenbeck
  double shear_force_rise = 3e-3;            // m, length scale of the shear force's rise
  double shear_hardening = 0.1;              // residual growth over the test, fraction
  double contraction_base = 0.3e-3;          // m, initial contraction at zero normal load
  double contraction_per_load = 0.01e-6;     // m/N
  double contraction_length = 1.5e-3;        // m
  double dilation_onset = 3e-3;              // m
  double vertical_noise = 20e-6;             // m, Ornstein-Uhlenbeck, shear
  double normal_force_wander = 200;          // N, sd of the manual normal load during shear
  int stopped_shear_tests = 2;               // per ballast, stopped between 25.5 and 29.5 mm
  double tilt_limit = 0.0175;                // rad (1 deg): a stopped test reaches it at its end
};

// One test's construction (SI): what the file's '# construction:' line records.
struct CompressionPlan {
  std::string ballast;
  int repeat = 0;
  std::uint64_t seed = 0;
  double stiffness = 0;        // N/m, B as planned (then as calibrated, see calibrate_stiffness)
  double target_stiffness = 0; // N/m, the B that the recording's measured slope reproduces
  double initial_path = 0;     // m
  double settlement = 0;       // m per cycle
  double tilt_per_path = 0, tilt_direction = 0;  // rad/m, rad
};

struct ShearPlan {
  std::string ballast;
  int repeat = 0;
  std::uint64_t seed = 0;
  double normal_load = 0;      // N
  double tan_friction = 0;     // residual shear force / normal load
  double tan_dilation = 0;     // dilation slope between 15 and 25 mm
  double contraction = 0;      // m
  double stop_path = 0;        // m
  double tilt_rate = 0;        // rad/m
  double tilt_direction = 0;   // rad
};

// What one file holds, in SI.
struct SensorSeries {
  std::vector<double> time, normal_force, shear_path, shear_force;
  std::array<std::vector<double>, 4> sensors;
  std::vector<int> loading_branch;  // compression: the cycle whose loading branch a sample is on, else -1
};

using SensorPositions = std::array<std::array<double, 2>, 4>;

SensorSeries simulate_compression(const CompressionPlan& plan, const CompressionProgramme& programme,
                                  const SurrogateKnobs& knobs, const SensorPositions& positions, double sample_interval);
// B as the paper measures it: the least-squares slope of force over the mean sensor path on each
// loading branch between f_lo and f_hi, averaged over the branches. Throws DataError without data.
double loading_stiffness(const SensorSeries& s, double f_lo, double f_hi);
// The plan with its stiffness scaled until the measured B (window: second to second-last level)
// equals the planned one: noise and manual levels would otherwise bias it by a percent or two.
CompressionPlan calibrate_stiffness(CompressionPlan plan, const CompressionProgramme& programme, const SurrogateKnobs& knobs,
                                    const SensorPositions& positions, double sample_interval);
SensorSeries simulate_shear(const ShearPlan& plan, const ShearProgramme& programme, const SurrogateKnobs& knobs,
                            const SensorPositions& positions, double sample_interval);

struct SurrogatePlans {
  std::vector<CompressionPlan> compression;
  std::vector<ShearPlan> shear;
};
// Throws DataError when a programme load has no published target.
SurrogatePlans plan_surrogate_set(const SurrogateTargets& targets, const ShearProgramme& shear,
                                  std::uint64_t seed, const SurrogateKnobs& knobs);

struct SurrogateRequest {
  SurrogateTargets targets;
  CompressionProgramme compression;
  ShearProgramme shear;
  std::uint64_t seed = 0;
  SurrogateKnobs knobs;
  SensorPositions sensor_positions{{{0.13, 0.13}, {-0.13, 0.13}, {-0.13, -0.13}, {0.13, -0.13}}};
  std::string code_version;
};

// Writes every file (semicolon-delimited, decimal comma, German headers: the dialect the parser
// reads) and <dir>/manifest.json, each atomically, and returns the manifest. progress may be null.
Manifest write_surrogate_set(const SurrogateRequest& request, const std::filesystem::path& dir,
                             std::ostream* progress = nullptr);

}  // namespace ballast::data
