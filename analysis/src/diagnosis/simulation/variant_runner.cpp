#include "ballast/analysis/diagnosis/variant_runner.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ballast/dem/geometry/specimen_cloud.h"
#include "ballast/dem/mechanisms/frame_deflection.h"
#include "ballast/dem/protocols/test_plan.h"
#include "ballast/dem/protocols/test_rig.h"
#include "ballast/dem/protocols/test_run.h"
#include "ballast/dem/specimen/make_specimen.h"
#include "ballast/version.h"

namespace ballast::analysis::diagnosis {
namespace {

// FNV-1a over the key's text: a file name, checked against the key stored inside the file.
std::string hash_of(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

Study load_study_patched(const std::filesystem::path& config, const std::string& profile, const nlohmann::json& patch) {
  std::ifstream in(config);
  if (!in) throw ConfigError(config.string() + ": cannot open");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(config.string() + ": " + e.what());
  }
  if (!profile.empty()) {
    if (!doc["profiles"].contains(profile)) throw ConfigError(config.string() + ": /profiles/" + profile + ": no such profile");
    doc["profiles"][profile].merge_patch(patch);
  } else {
    doc.merge_patch(patch);
  }
  return parse_study(doc, config.string(), profile);
}

VariantRunner::VariantRunner(Study study, std::string specimen_model, std::filesystem::path cache)
    : study_(std::move(study)), specimen_model_(std::move(specimen_model)), cache_(std::move(cache)) {
  if (!cache_.empty()) std::filesystem::create_directories(cache_);
}

const dem::Simulation& VariantRunner::specimen(std::uint64_t seed) {
  if (auto found = specimens_.find(seed); found != specimens_.end()) return found->second;
  const dem::SpecimenSettings settings = dem::specimen_settings(study_, specimen_model_, seed);
  const nlohmann::json key = {{"recipe", study_.resolved["specimen"]}, {"clump", study_.resolved["clump"]},
                              {"model", specimen_model_}, {"seed", seed}, {"code", code_version()}};
  const std::filesystem::path file = cache_.empty() ? "" : cache_ / ("specimen-" + hash_of(key.dump()) + ".snap");
  if (!file.empty() && std::filesystem::exists(file)) {
    dem::Simulation sim("cdm");
    dem::read_specimen_info(file, &sim);
    return specimens_.emplace(seed, std::move(sim)).first->second;
  }
  const dem::SpecimenCloud cloud =
      dem::specimen_cloud(study_.clump, study_.specimen, settings.ballast.density, seed);
  dem::Specimen made = dem::make_specimen(settings, cloud);
  if (!file.empty()) dem::save_specimen(made, file);
  return specimens_.emplace(seed, std::move(made.sim)).first->second;
}

Recording VariantRunner::run(const dem::ModelVariant& v, const TestRequest& r) { return run(v, r, study_); }

Recording VariantRunner::run(const dem::ModelVariant& v, const TestRequest& r, const Study& programme) {
  const dem::TestPlan plan =
      r.kind == TestKind::compression ? dem::compression_plan(programme) : dem::shear_plan(programme, r.normal_load);
  // The frame's deflection is added after the run (frame_deflection.h): variants that differ only in
  // it share one simulation.
  dem::ModelVariant specimen_side = v;
  specimen_side.frame_compliance = 0;
  const nlohmann::json key = {{"variant", specimen_side.to_json()}, {"plan", plan.to_json()},
                              {"specimen", specimen_model_}, {"recipe", study_.resolved["specimen"]},
                              {"seed", r.seed},              {"code", code_version()}};
  const std::string hash = hash_of(key.dump());
  if (auto found = memo_.find(hash); found != memo_.end() && found->second.meta.parameters == key) {
    ++hits_;
    Recording rec = found->second;
    dem::add_frame_deflection(rec, v.frame_compliance);
    return rec;
  }
  const std::filesystem::path file = cache_.empty() ? "" : cache_ / ("run-" + hash + ".h5");
  if (!file.empty() && std::filesystem::exists(file)) {
    Recording cached = read_hdf5(file);
    if (cached.meta.parameters == key) {
      ++hits_;
      memo_[hash] = cached;
      dem::add_frame_deflection(cached, v.frame_compliance);
      return cached;
    }
  }
  dem::RigSetup setup = dem::rig_setup(study_, v.ballast, v.law, v.law_options);
  setup.plate_tilt_compliance = v.plate_tilt_compliance;
  dem::RiggedTest rig = dem::rig_test(specimen(r.seed), setup);
  const auto started = std::chrono::steady_clock::now();
  Recording rec = dem::run_test(std::move(rig), plan, {}).recording;
  ++simulations_;
  // One line per simulation run (cache hits are silent): a diagnosis runs dozens to hundreds.
  std::cerr << "  simulation " << simulations_ << " (" << hits_ << " from the cache): "
            << (r.kind == TestKind::compression ? "compression" : "shear") << ", seed " << r.seed << ", "
            << std::fixed << std::setprecision(1)
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() << " s\n"
            << std::defaultfloat;
  rec.meta.source = Source::simulation;
  rec.meta.ballast = v.ballast.name;
  rec.meta.test_kind = r.kind;
  rec.meta.normal_load = r.normal_load;
  rec.meta.repeat = static_cast<int>(r.seed);
  rec.meta.seed = r.seed;
  rec.meta.parameters = key;
  rec.meta.code_version = code_version();
  if (!file.empty()) write_hdf5(rec, file);
  memo_[hash] = rec;
  dem::add_frame_deflection(rec, v.frame_compliance);
  return rec;
}

}  // namespace ballast::analysis::diagnosis
