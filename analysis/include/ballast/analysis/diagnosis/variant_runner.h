#pragma once
// Forward simulations for the diagnosis: the study's compression or shear test of a model variant
// (solver/include/ballast/dem/mechanisms/mechanism.h) on a specimen made from a seed, as a
// results-schema recording. Specimens and recordings are cached on disk under keys that hash
// everything they depend on, so a rerun of a diagnosis costs no simulation; so are runs that the
// specimen's physics stopped (dem::TestStopped), which fail again from the cache.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ballast/config.h"
#include "ballast/dem/mechanisms/mechanism.h"
#include "ballast/dem/simulation.h"
#include "ballast/dem/specimen/make_specimen.h"
#include "ballast/recording.h"

namespace ballast::analysis::diagnosis {

struct TestRequest {
  TestKind kind = TestKind::compression;
  double normal_load = 0;  // N, shear tests: the nominal load
  std::uint64_t seed = 1;  // the repeat: its specimen's seed is specimen_seed(*this)
  // The load applied is normal_load times this: the concealed generator's operator misses the
  // nominal load, but the specimen, built before the load is set, is that of the nominal one.
  double load_factor = 1;
};

// The seed of the specimen a test runs on. In the laboratory every test is built afresh, so the
// shear tests of one repeat at different normal loads share no specimen, and neither do they here:
// the residuals' chi-square takes features of different tests as independent. With one specimen
// for every load, a specimen that happened to jam across the shear plane raised phi at all three
// loads at once (a false finding on the tiny box's null case, measured). A compression test runs on
// the seed itself; a shear test on a mix of the seed and its nominal normal load in newtons.
std::uint64_t specimen_seed(const TestRequest& r);

// A forward run stopped by the specimen's physics (a sphere left the box, the plate force is not
// finite): the variant is unfit, not the input. The message names the test, the seed and why.
struct SimulationFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A study with a JSON merge patch applied over one of its profiles (e.g. a tiny box for tests).
Study load_study_patched(const std::filesystem::path& config, const std::string& profile, const nlohmann::json& patch);

class VariantRunner {
 public:
  // specimen_model: the study's model whose recipe settles and compacts the specimens (the test's
  // law and material start afresh on its geometry, as in the paper). cache: "" for none.
  VariantRunner(Study study, std::string specimen_model, std::filesystem::path cache);

  Recording run(const dem::ModelVariant& v, const TestRequest& r);
  // The same under a load programme of its own (the concealed generator's jittered one).
  Recording run(const dem::ModelVariant& v, const TestRequest& r, const Study& programme);

  // A batch: what the caches do not hold runs in parallel, one simulation per thread; the results
  // come back in the jobs' order and equal those of one run() each. If a run stops, SimulationFailed
  // names the first job (in the batch's order) known to stop; the runs still going are abandoned,
  // those that ended are cached. A job whose failure is known already fails the batch before any run.
  struct Job {
    dem::ModelVariant variant;
    TestRequest request;
    const Study* programme;  // the load programme (a jittered copy); null: the study's own
  };
  std::vector<Recording> run_all(const std::vector<Job>& jobs);
  // What the caches do not hold of several batches, run as one so that both threads stay busy to
  // its end (a batch's last run otherwise leaves the other thread idle), then read from the cache
  // by the run_all calls that follow. Where a run stops, only the rest of its own batch is
  // abandoned (as run_all would), and the failure is cached for run_all to report; a batch with a
  // failure already known is not run. Never throws SimulationFailed.
  void prefetch(const std::vector<std::vector<Job>>& batches);
  static std::vector<Job> jobs_of(const dem::ModelVariant& v, const std::vector<TestRequest>& tests,
                                  const std::vector<std::uint64_t>& seeds);
  std::vector<Recording> run_all(const dem::ModelVariant& v, const std::vector<TestRequest>& requests);
  // Every test on every seed (the tests' own seeds ignored), tests outermost.
  std::vector<Recording> run_all(const dem::ModelVariant& v, const std::vector<TestRequest>& tests,
                                 const std::vector<std::uint64_t>& seeds);

  const Study& study() const { return study_; }
  int simulations() const { return simulations_; }  // run, not read from the cache
  int cache_hits() const { return hits_; }

 private:
  // The batches' runs side by side; with `prefetching`, failures are left for a later run_all to throw.
  std::vector<Recording> run_batch(const std::vector<std::vector<Job>>& batches, bool prefetching);
  const dem::Simulation& specimen(std::uint64_t seed);
  std::filesystem::path specimen_file(std::uint64_t seed) const;  // "" without a cache
  dem::Specimen make_specimen(std::uint64_t seed) const;
  // Those of `seeds` not yet made, made side by side, one per thread.
  void make_specimens(const std::vector<std::uint64_t>& seeds);
  std::optional<Recording> cached(const std::string& hash, const nlohmann::json& key);
  std::optional<std::string> known_failure(const std::string& hash, const nlohmann::json& key);
  std::filesystem::path failure_file(const std::string& hash) const;

  Study study_;
  std::string specimen_model_;
  std::filesystem::path cache_;
  std::map<std::uint64_t, dem::Simulation> specimens_;
  std::map<std::string, Recording> memo_;  // runs of this process, by key hash (before the frame's deflection)
  std::map<std::string, std::string> failures_;  // runs that stopped, by key hash: why
  int simulations_ = 0, hits_ = 0;
};

}  // namespace ballast::analysis::diagnosis
