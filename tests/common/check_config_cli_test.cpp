// check-config as the workflow uses it: one model's resolved study file, and values by JSON pointer.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "ballast/config.h"

namespace {

const std::string kPaper = std::string(BALLAST_SOURCE_DIR) + "/config/paper.json";

std::string run(const std::string& args, int* status) {
  const std::string out = "check_config_cli.out";
  *status = std::system((std::string(CHECK_CONFIG_EXE) + " " + args + " > " + out + " 2>&1").c_str());
  std::ifstream in(out);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(CheckConfigCli, ModelFileHoldsOnlyThatModelAndLoadsAgain) {
  int status = 0;
  run(kPaper + " -p quick -m kieselkalk_cdm -o kieselkalk.json", &status);
  ASSERT_EQ(status, 0);
  const ballast::Study s = ballast::load_study("kieselkalk.json");
  EXPECT_EQ(s.models.size(), 1u);
  EXPECT_EQ(s.materials.count("calcite"), 0u);  // an edit of Calcite cannot change this file
  EXPECT_EQ(s.materials.count("steel"), 1u);
  // The quick profile is applied (config/paper.json: quick has 2 repeats and a 120 mm box).
  EXPECT_EQ(s.repeats, 2);
  EXPECT_DOUBLE_EQ(s.specimen.box.length, 0.12);
}

TEST(CheckConfigCli, HmModelKeepsTheBallastItIsComparedWith) {
  int status = 0;
  run(kPaper + " -m calcite_hm -o hm.json", &status);
  ASSERT_EQ(status, 0);
  const ballast::Study s = ballast::load_study("hm.json");
  EXPECT_EQ(s.materials.count("calcite_hm"), 1u);
  EXPECT_EQ(s.materials.count("calcite"), 1u);
}

TEST(CheckConfigCli, GetPrintsStringsBareAndObjectsAsJson) {
  int status = 0;
  EXPECT_EQ(run(kPaper + " --get /models/calcite_hm/law", &status), "hertz_mindlin\n");
  EXPECT_EQ(status, 0);
  const std::string material = run(kPaper + " --get /materials/kieselkalk", &status);
  EXPECT_EQ(nlohmann::json::parse(material)["young"], "30 GPa");
  run(kPaper + " --get /materials/basalt", &status);
  EXPECT_NE(status, 0);
  const std::string err = run(kPaper + " -m granite_cdm -o x.json", &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(err.find("granite_cdm"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists("x.json"));
}

}  // namespace
