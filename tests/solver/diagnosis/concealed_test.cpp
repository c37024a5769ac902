// The blind benchmark makes every case's concealed recordings first, the cases' generators side by
// side, and the recordings that run the same simulations (the null case, frame compliance, which
// is added after the run, and a planted case's unplanted twin) with one generator in turn. Each
// generator's noise and jitter are one random stream, whose draws for a test follow the length of
// the test before. Expected: the recordings of frame compliance (made from the null case's runs)
// and of creep (made beside them) equal, bit for bit and meta for meta, to what make_concealed
// writes for the case alone, with a runner of its own; the twin equal to the null case. Two
// repeats, so that the second test's draws depend on the first's. On the tiny box of analysis/diagnosis/tiny-profile.json.
#include <unistd.h>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "tiny_study.h"

namespace ballast::analysis::diagnosis {
namespace {

TEST(DiagnosisConcealed, CasesMadeSideBySideEqualEachCaseMadeAlone) {
  const Study study = tiny_study();
  BenchmarkSettings s;
  s.work = std::filesystem::temp_directory_path() / ("diagnosis-concealed-" + std::to_string(getpid()));
  s.cache = "";  // the shared runs can come only from the generator's memory
  s.base = model_variant(study, "calcite_cdm");
  s.cases = {{"null", "", nlohmann::json::object(), ""},
             {"frame_compliance", "frame_compliance", {{"compliance", 3e-7}}, ""},
             {"contact_creep", "contact_creep", {{"creep_time", 0.25}}, ""}};
  s.tests = {{TestKind::compression, 0, 0}};
  s.noise.seeds = {1, 2};
  make_every_concealed(study, s);

  const std::filesystem::path alone = s.work / "alone";
  const auto compare = [&](const ConcealedCase& c, const std::filesystem::path& dir) {
    VariantRunner runner(study, "calcite_cdm", "");
    make_concealed(runner, s.base, c, s.noise, s.tests, alone / "recordings", alone / "truth.json");
    const std::vector<Recording> expected = read_recordings(alone / "recordings");
    const std::vector<Recording> made = read_recordings(dir / "recordings");
    ASSERT_EQ(made.size(), 2u) << c.name;
    ASSERT_EQ(made.size(), expected.size()) << c.name;
    for (std::size_t k = 0; k < made.size(); ++k) EXPECT_TRUE(made[k] == expected[k]) << c.name << ", repeat " << k + 1;
    std::filesystem::remove_all(alone);
  };
  compare(s.cases[1], s.work / "frame_compliance");
  compare(s.cases[2], s.work / "contact_creep");
  // The twin is the null case made again: the same plant (none) and the same draws.
  EXPECT_TRUE(read_recordings(s.work / "contact_creep" / "unplanted" / "recordings") ==
              read_recordings(s.work / "null" / "recordings"));
  // The frame's deflection is in the recordings that share the null case's runs.
  EXPECT_FALSE(read_recordings(s.work / "null" / "recordings") ==
               read_recordings(s.work / "frame_compliance" / "recordings"));
  std::filesystem::remove_all(s.work);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
