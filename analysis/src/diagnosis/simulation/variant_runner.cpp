#include "ballast/analysis/diagnosis/variant_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>

#include "ballast/atomic_file.h"
#include "ballast/dem/geometry/specimen_cloud.h"
#include "ballast/dem/mechanisms/frame_deflection.h"
#include "ballast/dem/protocols/test_plan.h"
#include "ballast/dem/protocols/test_rig.h"
#include "ballast/dem/protocols/test_run.h"
#include "ballast/dem/specimen/make_specimen.h"
#include "ballast/version.h"
#include "on_threads.h"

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

std::string describe(const TestRequest& r) {
  std::ostringstream out;
  if (r.kind == TestKind::compression) out << "compression";
  else out << "shear at " << r.normal_load / 1e3 << " kN";
  out << ", seed " << r.seed;
  return out.str();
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

std::uint64_t specimen_seed(const TestRequest& r) {
  if (r.kind == TestKind::compression) return r.seed;
  // splitmix64's finaliser (Steele et al. 2014) over seed and load, so nearby seeds and loads give
  // unrelated specimens.
  std::uint64_t z = r.seed + 0x9E3779B97F4A7C15ull * (1 + static_cast<std::uint64_t>(std::llround(r.normal_load)));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::filesystem::path VariantRunner::specimen_file(std::uint64_t seed) const {
  const nlohmann::json key = {{"recipe", study_.resolved["specimen"]}, {"clump", study_.resolved["clump"]},
                              {"model", specimen_model_}, {"seed", seed}, {"code", code_version()}};
  return cache_.empty() ? "" : cache_ / ("specimen-" + hash_of(key.dump()) + ".snap");
}

dem::Specimen VariantRunner::make_specimen(std::uint64_t seed) const {
  const dem::SpecimenSettings settings = dem::specimen_settings(study_, specimen_model_, seed);
  const dem::SpecimenCloud cloud = dem::specimen_cloud(study_.clump, study_.specimen, settings.ballast.density, seed);
  return dem::make_specimen(settings, cloud);
}

const dem::Simulation& VariantRunner::specimen(std::uint64_t seed) {
  make_specimens({seed});
  return specimens_.at(seed);
}

void VariantRunner::make_specimens(const std::vector<std::uint64_t>& wanted) {
  // The snapshots are read and written here, on the calling thread, as all of a runner's files are:
  // its workers only simulate. Runners themselves may work side by side (the blind benchmark's
  // generators), which the HDF5 library allows only where it is built thread-safe (checked where
  // it is included: recording_hdf5.cpp, h5.cpp).
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t seed : wanted) {
    if (specimens_.count(seed) || std::find(seeds.begin(), seeds.end(), seed) != seeds.end()) continue;
    const std::filesystem::path file = specimen_file(seed);
    if (!file.empty() && std::filesystem::exists(file)) {
      dem::Simulation sim("cdm");
      dem::read_specimen_info(file, &sim);
      specimens_.emplace(seed, std::move(sim));
      continue;
    }
    seeds.push_back(seed);
  }
  // One specimen per thread (its bits do not depend on the thread count).
  std::vector<std::optional<dem::Specimen>> made(seeds.size());
  on_threads(seeds.size(), [&](std::size_t m) { made[m] = make_specimen(seeds[m]); });
  for (std::size_t m = 0; m < seeds.size(); ++m) {
    if (const std::filesystem::path file = specimen_file(seeds[m]); !file.empty()) dem::save_specimen(*made[m], file);
    specimens_.emplace(seeds[m], std::move(made[m]->sim));
  }
}

Recording VariantRunner::run(const dem::ModelVariant& v, const TestRequest& r) { return run(v, r, study_); }

Recording VariantRunner::run(const dem::ModelVariant& v, const TestRequest& r, const Study& programme) {
  return run_all({{v, r, &programme}}).front();
}

std::vector<Recording> VariantRunner::run_all(const dem::ModelVariant& v, const std::vector<TestRequest>& requests) {
  std::vector<Job> jobs;
  for (const TestRequest& r : requests) jobs.push_back({v, r, &study_});
  return run_all(jobs);
}

std::vector<VariantRunner::Job> VariantRunner::jobs_of(const dem::ModelVariant& v, const std::vector<TestRequest>& tests,
                                                       const std::vector<std::uint64_t>& seeds) {
  std::vector<Job> jobs;
  for (TestRequest t : tests)
    for (std::uint64_t seed : seeds) {
      t.seed = seed;
      jobs.push_back({v, t, nullptr});
    }
  return jobs;
}

std::vector<Recording> VariantRunner::run_all(const dem::ModelVariant& v, const std::vector<TestRequest>& tests,
                                              const std::vector<std::uint64_t>& seeds) {
  return run_all(jobs_of(v, tests, seeds));
}

std::vector<Recording> VariantRunner::run_all(const std::vector<Job>& jobs) { return run_batch({jobs}, false); }

void VariantRunner::prefetch(const std::vector<std::vector<Job>>& batches) { run_batch(batches, true); }

std::vector<Recording> VariantRunner::run_batch(const std::vector<std::vector<Job>>& batches, bool prefetching) {
  std::vector<Job> jobs;
  std::vector<std::size_t> batch_of;
  for (std::size_t b = 0; b < batches.size(); ++b)
    for (Job job : batches[b]) {
      if (!job.programme) job.programme = &study_;
      jobs.push_back(std::move(job));
      batch_of.push_back(b);
    }
  // A batch fails as a whole once one of its runs stops: the others are abandoned at their next
  // sample, or not started. (A variant that sends a sphere out of the box can leave another run
  // of it crawling, every step rebuilding the lists round spheres metres away: measured, two such
  // runs went on for 40 minutes once nothing abandoned them.)
  std::vector<std::atomic<bool>> abandoned(batches.size());
  const std::size_t n = jobs.size();
  std::vector<Recording> out(n);
  std::vector<dem::TestPlan> plans;
  std::vector<nlohmann::json> keys(n);
  std::vector<std::string> hashes(n);
  std::vector<std::size_t> misses;
  for (std::size_t k = 0; k < n; ++k) {
    const Job& job = jobs[k];
    plans.push_back(job.request.kind == TestKind::compression
                        ? dem::compression_plan(*job.programme)
                        : dem::shear_plan(*job.programme, job.request.normal_load * job.request.load_factor));
    const dem::TestPlan& plan = plans.back();
    // The frame's deflection is added after the run (frame_deflection.h): variants that differ only
    // in it share one simulation.
    dem::ModelVariant specimen_side = job.variant;
    specimen_side.frame_compliance = 0;
    keys[k] = {{"variant", specimen_side.to_json()}, {"plan", plan.to_json()},
               {"specimen", specimen_model_},        {"recipe", study_.resolved["specimen"]},
               {"seed", job.request.seed},           {"specimen_seed", specimen_seed(job.request)},
               {"code", code_version()}};
    hashes[k] = hash_of(keys[k].dump());
    if (const std::optional<Recording> found = cached(hashes[k], keys[k])) {
      out[k] = *found;
      ++hits_;
    } else if (const auto why = known_failure(hashes[k], keys[k])) {
      ++hits_;
      if (!prefetching) throw SimulationFailed(describe(job.request) + ": " + *why);
      abandoned[batch_of[k]] = true;
    } else if (std::find(hashes.begin(), hashes.begin() + static_cast<std::ptrdiff_t>(k), hashes[k]) ==
               hashes.begin() + static_cast<std::ptrdiff_t>(k)) {
      misses.push_back(k);
    }
  }
  std::vector<std::uint64_t> seeds;
  for (std::size_t k : misses) seeds.push_back(specimen_seed(jobs[k].request));
  make_specimens(seeds);  // before the runs, which only read them
  // The runs are independent: one per thread (on_threads); the runs that ended are cached.
  std::vector<std::optional<std::string>> stopped(misses.size());
  std::vector<char> ran(misses.size(), 0);
  struct Abandoned {};
  static std::mutex progress;  // one per process: runners side by side print to one stream
  const auto run_one = [&](std::size_t m) {
    const std::size_t k = misses[m];
    std::atomic<bool>& abandon = abandoned[batch_of[k]];
    if (abandon) return;
    dem::RunControl control;
    control.on_sample = [&](const dem::Simulation&, const dem::Rig&) {
      if (abandon) throw Abandoned{};
    };
    const Job& job = jobs[k];
    const auto started = std::chrono::steady_clock::now();
    dem::RigSetup setup = dem::rig_setup(study_, job.variant.ballast, job.variant.law, job.variant.law_options);
    setup.plate_tilt_compliance = job.variant.plate_tilt_compliance;
    dem::RiggedTest test = dem::rig_test(specimens_.at(specimen_seed(job.request)), setup);
    Recording rec;
    try {
      rec = dem::run_test(std::move(test), plans[k], control).recording;
    } catch (const Abandoned&) {
      return;
    } catch (const dem::TestStopped& e) {
      stopped[m] = e.what();
      abandon = true;
      const std::lock_guard<std::mutex> lock(progress);
      std::cerr << "  simulation " << ++simulations_ << " stopped: " << describe(job.request) << ": " << e.what() << "\n";
      return;
    }
    rec.meta.source = Source::simulation;
    rec.meta.ballast = job.variant.ballast.name;
    rec.meta.test_kind = job.request.kind;
    rec.meta.normal_load = job.request.normal_load;
    rec.meta.repeat = static_cast<int>(job.request.seed);
    rec.meta.seed = specimen_seed(job.request);  // the repeat is job.request.seed
    rec.meta.parameters = keys[k];
    rec.meta.code_version = code_version();
    out[k] = std::move(rec);
    ran[m] = 1;
    // One line per simulation run (cache hits are silent): a diagnosis runs dozens to hundreds.
    const std::lock_guard<std::mutex> lock(progress);
    std::cerr << "  simulation " << ++simulations_ << " (" << hits_ << " from the cache): " << describe(job.request)
              << ", " << std::fixed << std::setprecision(1)
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() << " s\n"
              << std::defaultfloat;
  };
  on_threads(misses.size(), run_one);
  for (std::size_t m = 0; m < misses.size(); ++m) {
    const std::size_t k = misses[m];
    if (stopped[m]) {
      failures_[hashes[k]] = *stopped[m];
      if (!cache_.empty())
        write_text_atomically(failure_file(hashes[k]), nlohmann::json{{"key", keys[k]}, {"error", *stopped[m]}}.dump(1) + "\n");
      continue;
    }
    if (!ran[m]) continue;
    if (!cache_.empty()) write_hdf5(out[k], cache_ / ("run-" + hashes[k] + ".h5"));
    memo_[hashes[k]] = out[k];
  }
  if (prefetching) return {};
  for (std::size_t k = 0; k < n; ++k)
    if (const auto why = failures_.find(hashes[k]); why != failures_.end())
      throw SimulationFailed(describe(jobs[k].request) + ": " + why->second);
  for (std::size_t k = 0; k < n; ++k) {
    if (out[k].meta.parameters.is_null()) out[k] = memo_.at(hashes[k]);  // a repeat of an earlier job in the batch
    dem::add_frame_deflection(out[k], jobs[k].variant.frame_compliance);
  }
  return out;
}

std::filesystem::path VariantRunner::failure_file(const std::string& hash) const {
  return cache_ / ("stopped-" + hash + ".json");
}

std::optional<std::string> VariantRunner::known_failure(const std::string& hash, const nlohmann::json& key) {
  if (auto found = failures_.find(hash); found != failures_.end()) return found->second;
  if (cache_.empty() || !std::filesystem::exists(failure_file(hash))) return std::nullopt;
  std::ifstream in(failure_file(hash));
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || j.value("key", nlohmann::json()) != key || !j.contains("error")) return std::nullopt;
  return failures_[hash] = j.at("error").get<std::string>();
}

std::optional<Recording> VariantRunner::cached(const std::string& hash, const nlohmann::json& key) {
  if (auto found = memo_.find(hash); found != memo_.end() && found->second.meta.parameters == key) return found->second;
  const std::filesystem::path file = cache_.empty() ? "" : cache_ / ("run-" + hash + ".h5");
  if (file.empty() || !std::filesystem::exists(file)) return std::nullopt;
  Recording r = read_hdf5(file);
  if (r.meta.parameters != key) return std::nullopt;
  memo_[hash] = r;
  return r;
}

}  // namespace ballast::analysis::diagnosis
