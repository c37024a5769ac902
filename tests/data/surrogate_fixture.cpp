#include "surrogate_fixture.h"

#include <unistd.h>

#include "ballast/data/parse_recording.h"

namespace ballast::data::testing {

std::vector<const Recording*> SurrogateSet::select(const std::string& ballast, TestKind kind, double normal_load) const {
  std::vector<const Recording*> out;
  for (const auto& r : recordings)
    if (r.meta.ballast == ballast && r.meta.test_kind == kind && (kind == TestKind::compression || r.meta.normal_load == normal_load))
      out.push_back(&r);
  return out;
}

SurrogateRequest paper_request(std::uint64_t seed) {
  const Study study = load_study(std::filesystem::path(BALLAST_SOURCE_DIR) / "config" / "paper.json");
  SurrogateRequest r;
  r.targets = load_targets(std::filesystem::path(BALLAST_SOURCE_DIR) / "data" / "surrogate-targets.json");
  r.compression = study.compression;
  r.shear = study.shear;
  r.seed = seed;
  r.code_version = "test";
  return r;
}

namespace {
struct RemovedAtExit {
  std::filesystem::path dir;
  ~RemovedAtExit() { std::filesystem::remove_all(dir); }
};
}  // namespace

const SurrogateSet& paper_surrogate_set() {
  static const SurrogateSet set = [] {
    SurrogateSet s;
    const Study study = load_study(std::filesystem::path(BALLAST_SOURCE_DIR) / "config" / "paper.json");
    s.request = paper_request(study.recordings.surrogate_seed);
    s.dir = std::filesystem::temp_directory_path() / ("ballast-surrogate-" + std::to_string(::getpid()));
    static const RemovedAtExit cleanup{s.dir};
    s.manifest = write_surrogate_set(s.request, s.dir);
    for (const auto& f : s.manifest.files) s.recordings.push_back(parse_recording(f, s.manifest));
    return s;
  }();
  return set;
}

}  // namespace ballast::data::testing
