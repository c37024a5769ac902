// The clump-template program on the study's configuration and on a broken copy of it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

struct ProgramRun {
  int status;
  std::string output;
};

ProgramRun run(const std::string& args) {
  const std::string command = std::string(CLUMP_TEMPLATE_PROGRAM) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  return {WEXITSTATUS(pclose(pipe)), out};
}

// Expected numbers: the paper's Sect. 3.1 and 3.3 (see clump_template_test and clump_count_test).
TEST(GeometryCli, PrintsThePapersTemplate) {
  const ProgramRun r = run("-c " BALLAST_SOURCE_DIR "/config/paper.json");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j.at("longest_axis_m").get<double>(), 25.6e-3, 1e-12);
  EXPECT_NEAR(j.at("volume_m3").get<double>(), 2.77764e-6, 1e-11);
  EXPECT_EQ(j.at("ballasts").at("calcite").at("clumps_per_specimen").get<int>(), 3317);
  EXPECT_EQ(j.at("ballasts").at("kieselkalk").at("clumps_per_specimen").get<int>(), 3519);
}

TEST(GeometryCli, OverlappingTemplateFailsNamingFileKeyAndSpheres) {
  std::ifstream in(BALLAST_SOURCE_DIR "/config/paper.json");
  nlohmann::json config = nlohmann::json::parse(in);
  config["clump"]["spheres"][1]["centre"][0] = "12 mm";  // 0.8 mm into sphere [0]
  const auto path = std::filesystem::temp_directory_path() / "ballast_overlapping_clump.json";
  std::ofstream(path) << config.dump();
  const ProgramRun r = run("-c " + path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, AllOf(HasSubstr(path.string()), HasSubstr("/clump/spheres"), HasSubstr("sphere [0]"),
                              HasSubstr("sphere [1]"), HasSubstr("overlap by 0.8 mm")));
}

TEST(GeometryCli, HelpDescribesTheProgram) {
  const ProgramRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("enclosing sphere"));
}

}  // namespace
