// The diagnosis programs' study options (analysis/diagnosis/apps/study_options.h): patches apply in
// the order given, and one that cannot be read is named.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "../../../analysis/diagnosis/apps/study_options.h"

namespace {

StudyOptions tiny(std::vector<std::string> more) {
  const std::string src = BALLAST_SOURCE_DIR;
  StudyOptions o;
  o.config = src + "/config/paper.json";
  o.profile = "quick";
  o.patches = {src + "/analysis/diagnosis/tiny-profile.json"};
  for (std::string& p : more) o.patches.push_back(std::move(p));
  return o;
}

TEST(DiagnosisStudyOptions, PatchesApplyInOrder) {
  // tiny-profile.json sets the 60 mm box and keeps the paper's settling friction of 0.2
  // (config/paper.json); dense-settling.json then lowers that alone.
  const ballast::Study plain = tiny({}).load();
  EXPECT_DOUBLE_EQ(plain.specimen.box.length, 0.06);
  EXPECT_DOUBLE_EQ(plain.specimen.settling_friction, 0.2);
  const StudyOptions o = tiny({std::string(BALLAST_SOURCE_DIR) + "/analysis/diagnosis/dense-settling.json"});
  const ballast::Study dense = o.load();
  EXPECT_DOUBLE_EQ(dense.specimen.box.length, 0.06);
  EXPECT_DOUBLE_EQ(dense.specimen.settling_friction, 0.01);
  EXPECT_NE(o.patched_as().find(", then "), std::string::npos) << o.patched_as();
}

TEST(DiagnosisStudyOptions, APatchThatIsNotJsonIsNamed) {
  const std::filesystem::path bad =
      std::filesystem::temp_directory_path() / ("ballast-bad-patch-" + std::to_string(getpid()) + ".json");
  std::ofstream(bad) << "{\"specimen\": {\n  \"settling_friction\": 0.01,\n}}\n";
  try {
    tiny({bad.string()}).load();
    ADD_FAILURE() << "no error";
  } catch (const ballast::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(bad.string() + ": not JSON"), std::string::npos) << what;
    EXPECT_NE(what.find("line 3"), std::string::npos) << what;  // nlohmann's position of the stray comma
  }
  std::filesystem::remove(bad);
  EXPECT_THROW(tiny({"/nonexistent/patch.json"}).load(), ballast::ConfigError);
}

}  // namespace
