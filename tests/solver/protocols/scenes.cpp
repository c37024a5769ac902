#include "scenes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <utility>

#include "ballast/atomic_file.h"
#include "ballast/dem/geometry/specimen_cloud.h"
#include "ballast/dem/specimen/make_specimen.h"

namespace ballast::dem::scenes {

namespace {

nlohmann::json tiny_profile() {
  return {
      {"specimen",
       {{"box", {{"length", "60 mm"}, {"width", "60 mm"}, {"height", "60 mm"}, {"split_height", "30 mm"}}},
        {"mass", "0.31 kg"},
        {"precompaction", {{"force", "0.4 kN"}, {"max_cycles", 4}}}}},
      {"compression",
       {{"levels", {"0.4 kN", "0.6 kN", "0.8 kN", "1.0 kN", "1.2 kN"}},
        {"unload_level", "0.04 kN"},
        {"cycles", 2},
        {"hold", "10 s"},
        {"long_hold", "20 s"},
        {"unload_hold", "10 s"},
        {"loading_rate", "16 N/s"},
        {"unloading_rate", "40 N/s"}}},
      {"shear", {{"normal_loads", {"0.4 kN", "0.8 kN", "1.2 kN"}}, {"path", "5 mm"}, {"consolidation_hold", "10 s"}}},
  };
}

nlohmann::json document(Scale scale) {
  std::ifstream in(std::string(BALLAST_SOURCE_DIR) + "/config/paper.json");
  nlohmann::json doc = nlohmann::json::parse(in);
  if (scale == Scale::tiny) doc["profiles"]["quick"].merge_patch(tiny_profile());
  return doc;
}

const char* name(Scale scale) { return scale == Scale::tiny ? "tiny" : "quick"; }

bool newer_than_this_program(const std::filesystem::path& file) {
  std::error_code ec;
  const auto exe_time = std::filesystem::last_write_time(std::filesystem::read_symlink("/proc/self/exe"), ec);
  return !ec && std::filesystem::exists(file) && std::filesystem::last_write_time(file) > exe_time;
}

}  // namespace

Study study(Scale scale, const nlohmann::json& patch) {
  nlohmann::json doc = document(scale);
  doc["profiles"]["quick"].merge_patch(patch);
  return parse_study(doc, std::string("paper.json (") + name(scale) + ")", "quick");
}

// ctest runs every test in its own process, and making a specimen takes seconds to minutes.
std::filesystem::path specimen_file(Scale scale, std::uint64_t seed) {
  const Study s = study(scale);
  const auto key = std::hash<std::string>{}(s.resolved.dump() + std::to_string(seed));
  const std::filesystem::path file = std::string(name(scale)) + "_specimen_" + std::to_string(key) + ".h5";
  if (!newer_than_this_program(file)) {
    const SpecimenSettings settings = specimen_settings(s, "calcite_cdm", seed);
    const SpecimenCloud cloud = specimen_cloud(s.clump, s.specimen, s.material("calcite").density, seed);
    save_specimen(make_specimen(settings, cloud), file);
  }
  return std::filesystem::absolute(file);
}

const Simulation& specimen(Scale scale, std::uint64_t seed) {
  static std::mutex mutex;
  static std::map<std::pair<Scale, std::uint64_t>, Simulation> made;
  std::lock_guard lock(mutex);
  auto found = made.find({scale, seed});
  if (found == made.end()) {
    Simulation sim{"cdm"};
    read_specimen_info(specimen_file(scale, seed), &sim);
    found = made.emplace(std::pair{scale, seed}, std::move(sim)).first;
  }
  return found->second;
}

std::filesystem::path config_file(Scale scale, const nlohmann::json& patch) {
  nlohmann::json doc = document(scale);
  doc["profiles"]["quick"].merge_patch(patch);
  const auto key = std::hash<std::string>{}(doc.dump());
  const std::filesystem::path file =
      std::filesystem::absolute(std::string(name(scale)) + "_paper_" + std::to_string(key) + ".json");
  write_text_atomically(file, doc.dump(2));
  return file;
}

RiggedTest rig(const Study& study, Scale scale, const Material& material, const std::string& law, std::uint64_t seed) {
  return rig_test(specimen(scale, seed), rig_setup(study, material, law));
}

ServoCheck servo_check(const std::vector<double>& inertial, const std::vector<double>& deviation, double cap) {
  ServoCheck c;
  const std::size_t n = std::min(inertial.size(), deviation.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (deviation[k] < 0) continue;
    if (inertial[k] > cap) {
      ++c.avalanche_samples;
      continue;
    }
    const bool calm = (k == 0 || inertial[k - 1] <= cap) && (k + 1 == n || inertial[k + 1] <= cap);
    if (calm) c.worst = std::max(c.worst, deviation[k]);
  }
  return c;
}

ServoCheck shear_servo(const Recording& shear, double load, double cap) {
  std::vector<double> deviation;
  for (double f : shear.values(channel::normal_force)) deviation.push_back(std::abs(f - load) / load);
  return servo_check(shear.values(channel::inertial_number), deviation, cap);
}

}  // namespace ballast::dem::scenes
