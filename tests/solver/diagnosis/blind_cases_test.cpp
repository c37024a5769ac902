// The blind benchmark's cases are checked before the first simulation. A case may name the model it
// is planted on and diagnosed from (contact yielding is planted on the Hertz-Mindlin model, the other
// mechanisms on the CDM, in one run); one that names a model the study lacks must stop the run at
// once, naming the case and the model, with nothing written.
#include <unistd.h>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/blind_benchmark.h"

namespace ballast::analysis::diagnosis {
namespace {

TEST(DiagnosisBlindCases, ACaseNamingAnUnknownModelStopsTheBenchmarkBeforeAnySimulation) {
  const std::string src = BALLAST_SOURCE_DIR;
  const Study study = load_study_patched(src + "/config/paper.json", "quick", nlohmann::json::object());
  BenchmarkSettings s;
  s.work = std::filesystem::temp_directory_path() / ("blind-cases-" + std::to_string(getpid()));
  s.base = model_variant(study, "calcite_cdm");
  s.cases = {{"null", "", nlohmann::json::object(), ""},
             {"yielding", "contact_yielding", nlohmann::json::object(), "calcite_hm"},
             {"typo", "frame_compliance", nlohmann::json::object(), "calcite_hn"}};
  s.tests = {{TestKind::compression, 0, 0}};
  try {
    blind_benchmark(study, s);
    ADD_FAILURE() << "a case on an unknown model ran";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("concealed case 'typo'"), std::string::npos) << what;
    EXPECT_NE(what.find("/models/calcite_hn: no such model"), std::string::npos) << what;
  }
  EXPECT_FALSE(std::filesystem::exists(s.work));
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
