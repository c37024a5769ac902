// The reduced blind benchmark (issue 11 acceptance): frame compliance, contact creep and a null case,
// compression tests only, on the tiny 60 mm box (analysis/diagnosis/tiny-profile.json), two
// concealed repeats and two simulated ones. The concealed recordings are made on the diagnosis's own
// specimen seeds: with about 40 clumps, specimen-to-specimen scatter (loading slopes 1 to 6 kN/mm,
// settlements 0.7 to 2.4 mm between two seeds, measured) hides any mechanism from two repeats, so here
// the repeat scatter comes only from the operator's jitter and the sensor noise. The full benchmark
// (analysis/diagnosis/README.md) uses specimens of their own. Expected: the planted mechanism ranked first, its main
// parameter within 25 %, Eq. 1 reduced by half; no finding in the null case. The numbers planted are
// in analysis/diagnosis/blind-cases-tiny.json. This is one draw of the jitter and the noise (seed 7):
// over draws 7-11 (blind-benchmark --noise-seed) the null and frame compliance cases passed every
// time and creep three times in five, its creep time refitted 42-50 % off in the other two
// (measured-tiny-benchmark.md, "Draws"); a change that moves the draw can fail here for that alone.
#include <chrono>
#include <cstdio>
#include <unistd.h>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "tiny_study.h"

namespace ballast::analysis::diagnosis {
namespace {

TEST(DiagnosisBlind, ReducedBenchmark) {
  const Study study = tiny_study();
  const nlohmann::json spec = read_source_json("analysis/diagnosis/blind-cases-tiny.json");
  BenchmarkSettings s;
  s.work = std::filesystem::temp_directory_path() / ("diagnosis-blind-" + std::to_string(getpid()));
  s.cache = s.work / "cache";  // the planted cases' unplanted twins are the null case's runs
  s.base = model_variant(study, "calcite_cdm");
  for (const auto& c : spec.at("cases"))
    s.cases.push_back({c.at("name"), c.value("mechanism", ""), c.value("parameters", nlohmann::json::object()), ""});
  s.diagnosis.steps = spec.at("steps");
  s.diagnosis.mechanisms = spec.at("mechanisms").get<std::vector<std::string>>();
  s.diagnosis.seeds = {1, 2};
  s.diagnosis.refit_on_moved = 3;  // as the whole catalogue's command (README.md) has it
  s.noise.seeds = {1, 2};
  s.tests = {{TestKind::compression, 0, 0}};
  const BenchmarkResult r = blind_benchmark(study, s);
  std::printf("%s", r.markdown().c_str());
  ASSERT_EQ(r.cases.size(), 3u);
  // The draw is part of the result: another noise seed is another benchmark.
  EXPECT_NE(r.markdown().find("specimens of seeds 1 2; noise seed 7:"), std::string::npos);
  EXPECT_EQ(r.to_json().at("noise").at("noise_seed").get<std::uint64_t>(), 7u);
  for (const auto& c : r.cases) {
    EXPECT_TRUE(c.score.pass) << c.planted.name << ": " << c.score.summary;
    // Compression only: B is the one summary metric, compared for the planted cases alone.
    EXPECT_EQ(c.summary.has_value(), !c.planted.mechanism.empty()) << c.planted.name;
    if (c.summary) {
      EXPECT_EQ(c.summary->metrics.size(), 1u) << c.planted.name;
    }
  }
  std::filesystem::remove_all(s.work);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
