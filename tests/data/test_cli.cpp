// The command-line programs end to end: make-surrogate -> parse-recordings -> HDF5 flagged as
// surrogate; clear errors and non-zero exits for bad input; --help everywhere.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "ballast/recording.h"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status;
  std::string output;
};

Outcome run(const std::string& command) {
  std::string output;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, p)) output.append(buffer, n);
  const int status = ::pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

class DataCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ballast-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  const std::string source_ = BALLAST_SOURCE_DIR;
  fs::path dir_;
};

TEST_F(DataCli, EveryProgramHasHelp) {
  for (const char* program : {MAKE_SURROGATE, PARSE_RECORDINGS, ZENODO_FETCH}) {
    const Outcome r = run(std::string(program) + " --help");
    EXPECT_EQ(r.status, 0) << program;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
  }
}

TEST_F(DataCli, SurrogateToHdf5KeepsTheFlag) {
  const std::string config = source_ + "/config/paper.json";
  Outcome r = run(std::string(MAKE_SURROGATE) + " -q --config " + config + " --targets " + source_ +
              "/data/surrogate-targets.json --out " + (dir_ / "s").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("36 SURROGATE recordings"), std::string::npos) << r.output;
  r = run(std::string(PARSE_RECORDINGS) + " -q --config " + config + " --source surrogate --surrogate-manifest " +
          (dir_ / "s" / "manifest.json").string() + " --out " + (dir_ / "h5").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const ballast::Recording rec = ballast::read_hdf5(dir_ / "h5" / "kieselkalk-shear-20kN-3.h5");
  EXPECT_TRUE(rec.meta.is_surrogate());
  EXPECT_DOUBLE_EQ(rec.meta.normal_load, 20e3);
  EXPECT_NE(rec.meta.note.find("surrogate: constructed, not measured"), std::string::npos);
  std::ifstream index(dir_ / "h5" / "index.json");
  const auto j = nlohmann::json::parse(index);
  EXPECT_EQ(j["source"], "surrogate");
  EXPECT_EQ(j["recordings"].size(), 36u);
}

TEST_F(DataCli, BadInputFailsNamingTheFileAndWritesNothing) {
  fs::create_directories(dir_ / "s");
  std::ofstream(dir_ / "s" / "bad.csv") << "# source: surrogate\nZeit [s];Kraft [kN]\n0;1\n2;x\n";
  std::ofstream(dir_ / "s" / "manifest.json")
      << R"({"schema": "ballast-data-manifest", "version": 1, "sensor_positions": [[1,1],[-1,1],[-1,-1],[1,-1]],
            "layouts": {"l": {"columns": [{"header": "Zeit", "quantity": "time"}, {"header": "Kraft", "quantity": "normal_force"}]}},
            "files": [{"path": "bad.csv", "source": "surrogate", "ballast": "calcite", "test_kind": "compression", "repeat": 1, "layout": "l"}]})";
  const Outcome r = run(std::string(PARSE_RECORDINGS) + " -q --config " + source_ + "/config/paper.json --source surrogate " +
                    "--surrogate-manifest " + (dir_ / "s" / "manifest.json").string() + " --out " + (dir_ / "h5").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad.csv:4:2: 'x' in column 'Kraft [kN]' is not a number"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "h5" / "index.json"));
}

TEST_F(DataCli, ZenodoFetchReportsAnUnreachableServer) {
  const Outcome r = run(std::string(ZENODO_FETCH) + " -q --base-url http://127.0.0.1:1 --attempts 1 --cache " + (dir_ / "z").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cannot connect"), std::string::npos) << r.output;
}

}  // namespace
