#pragma once
// Test scenes at two scales of config/paper.json:
//   quick: the quick profile as it is (120 x 120 mm box, about 265 clumps, loads x 0.16);
//   tiny:  the quick profile shrunk to a 60 x 60 mm box of about 40 clumps, loads x 0.04 (by area),
//          short holds and a 5 mm shear path, so that a whole test runs in seconds.
// Numbers from such boxes are smoke tests and trend checks, not a reproduction.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/config.h"
#include "ballast/recording.h"
#include "ballast/dem/protocols/test_plan.h"
#include "ballast/dem/protocols/test_rig.h"
#include "ballast/dem/simulation.h"

namespace ballast::dem::scenes {

enum class Scale { tiny, quick };

// The scale's study; patch: a JSON merge patch over its profile (test settings, not the specimen).
Study study(Scale scale, const nlohmann::json& patch = nlohmann::json::object());

// A specimen made by the specimen module from study(scale) for Calcite, kept in a file beside the
// test (remade when the test program is newer) and in memory for the process.
std::filesystem::path specimen_file(Scale scale, std::uint64_t seed = 1);
const Simulation& specimen(Scale scale, std::uint64_t seed = 1);
// paper.json with the scale's profile (and patch) as its "quick" profile, for tests of run-protocol.
std::filesystem::path config_file(Scale scale, const nlohmann::json& patch = nlohmann::json::object());

// The scale's specimen rigged for a test of `material` under `law` with `study`'s settings.
RiggedTest rig(const Study& study, Scale scale, const Material& material, const std::string& law,
               std::uint64_t seed = 1);

// How well a servo held its target. Small specimens give way in avalanches: the clumps under the
// plate snap past each other and the force drops until they jam again, whatever the plate does. The
// force is judged where the specimen is quasi-static: the recorded inertial number (the peak over
// tenths of the sample interval, recorder.h) at most the cap at the sample and at both neighbours
// (a collapse's onset falls on the sample before the fast one: measured with the interval-mean
// number this replaced, F_n 5.4 % low at I = 6.6e-4 just before a sample at 2.7e-3). Samples above
// the cap are counted.
struct ServoCheck {
  double worst = 0;                   // largest |F_n - target| / target over quasi-static samples
  std::size_t avalanche_samples = 0;  // samples with an inertial number above the cap
};
// The normal force of a shear test against its constant load.
ServoCheck shear_servo(const Recording& shear, double load, double cap);
// deviation[k]: sample k's |F_n - target| / target, negative where the sample is not judged.
ServoCheck servo_check(const std::vector<double>& inertial, const std::vector<double>& deviation, double cap);

}  // namespace ballast::dem::scenes
