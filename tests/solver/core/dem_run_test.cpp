// dem-run end to end: a scenario runs and records; --stop-at then --resume gives the same files as
// an uninterrupted run; bad scenarios fail with the file and key named and write nothing.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "ballast/recording.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string output;
};

Result run(const std::string& args) {
  const fs::path log = fs::temp_directory_path() / ("dem_run_test_" + std::to_string(::getpid()) + ".log");
  const int status = std::system((std::string(DEM_RUN) + " " + args + " > " + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

fs::path workdir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dem_run_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The example scenario, shortened, with its outputs beside it.
fs::path scenario(const fs::path& dir, const std::string& extra = "") {
  std::ifstream in(fs::path(BALLAST_SOURCE_DIR) / "solver/examples/drop_on_floor.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find("\"run\": {\"duration\": \"0.2 s\"}");
  s.replace(at, std::string("\"run\": {\"duration\": \"0.2 s\"}").size(), "\"run\": {\"duration\": \"0.06 s\"}" + extra);
  const fs::path file = dir / "scenario.json";
  std::ofstream(file) << s;
  return file;
}

TEST(SolverDemRun, HelpDescribesTheProgram) {
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("scenario"), std::string::npos);
  EXPECT_NE(r.output.find("--resume"), std::string::npos);
}

TEST(SolverDemRun, RunsTheExampleAndRecordsTheFloorForce) {
  const fs::path dir = workdir("example");
  const Result r = run(scenario(dir).string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("sphere-steps/s"), std::string::npos) << r.output;
  const ballast::Recording rec = ballast::read_hdf5(dir / "out/drop_on_floor.h5");
  EXPECT_EQ(rec.length(), 61u);  // every 1 ms from 0 to 0.059 s, and the end at 0.06 s
  EXPECT_EQ(rec.channel("floor_force_z").unit, "N");
  EXPECT_EQ(rec.channel(ballast::channel::time).unit, "s");
  EXPECT_NEAR(rec.values(ballast::channel::time).back(), 0.06, 1e-5);
  EXPECT_TRUE(fs::exists(dir / "out/drop_on_floor_end.h5"));
  EXPECT_TRUE(fs::exists(dir / "out/vtk/drop_spheres_000000.vtk"));
  EXPECT_TRUE(fs::exists(dir / "out/vtk/drop_walls_000003.vtk"));
}

TEST(SolverDemRun, StopAndResumeGivesTheUninterruptedFiles) {
  const fs::path straight = workdir("straight"), broken = workdir("broken");
  ASSERT_EQ(run(scenario(straight).string() + " -q").status, 0);
  const fs::path file = scenario(broken);
  const Result stopped = run(file.string() + " -q --stop-at 0.027");
  ASSERT_EQ(stopped.status, 0) << stopped.output;
  EXPECT_FALSE(fs::exists(broken / "out/drop_on_floor.h5"));
  const Result resumed = run(file.string() + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming at t = 0.027"), std::string::npos) << resumed.output;
  const auto a = ballast::read_hdf5(straight / "out/drop_on_floor.h5");
  auto b = ballast::read_hdf5(broken / "out/drop_on_floor.h5");
  b.meta.note = a.meta.note;  // names the scenario file, which lives elsewhere
  EXPECT_EQ(a, b);
}

TEST(SolverDemRun, BadScenariosNameTheFileAndKeyAndWriteNothing) {
  const fs::path dir = workdir("bad");
  const struct {
    std::string from, to, expect;
  } cases[] = {
      {"\"material\": \"calcite\", \"angular", "\"material\": \"granite\", \"angular", "/bodies/0/material: unknown material 'granite'"},
      {"\"skin\": \"0.5 mm\"", "\"skin\": \"0.5 kg\"", "/skin"},
      {"\"skin\": \"0.5 mm\"", "\"skni\": \"0.5 mm\"", "/skni: unknown key"},
      {"{\"rayleigh_fraction\": 0.3}", "0.001", "exceeds the stable limit"},
      {"{\"law\": \"hertz_mindlin\"}", "{\"law\": \"hooke\"}", "unknown contact law 'hooke'"},
  };
  for (const auto& c : cases) {
    std::string s;
    {
      std::ifstream in(scenario(dir));
      std::stringstream t;
      t << in.rdbuf();
      s = t.str();
    }
    const auto at = s.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    s.replace(at, c.from.size(), c.to);
    std::ofstream(dir / "scenario.json") << s;
    const Result r = run((dir / "scenario.json").string());
    EXPECT_NE(r.status, 0) << c.to;
    EXPECT_NE(r.output.find("scenario.json"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.to;
  }
  const Result missing = run((dir / "nothing.json").string());
  EXPECT_NE(missing.status, 0);
}

}  // namespace
