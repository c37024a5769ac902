// A run-protocol process killed (SIGKILL) part-way resumes from its last checkpoint and ends with
// the same recording, bit for bit, as a run that was never interrupted (issue 8, checkpoints).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ballast/recording.h"
#include "scenes.h"

extern char** environ;

namespace ballast::dem {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> arguments(const std::string& load, const fs::path& out, const fs::path& checkpoint,
                                   const std::string& every) {
  // A short test: a 2 mm shear path, and the virgin loading ten times faster than quasi-static.
  const fs::path config = scenes::config_file(
      scenes::Scale::tiny, {{"shear", {{"path", "2 mm"}}}, {"simulation", {{"servo", {{"max_inertial_number", 1e-2}}}}}});
  std::ifstream in(std::string(BALLAST_SOURCE_DIR) + "/config/paper.json");
  const nlohmann::json calcite = nlohmann::json::parse(in)["materials"]["calcite"];
  return {RUN_PROTOCOL, "--config", config.string(), "--profile", "quick", "--specimen",
          scenes::specimen_file(scenes::Scale::tiny).string(), "--material", calcite.dump(), "--law", "cdm",
          "--test", "shear", "--normal-load", load, "--ballast", "calcite", "--out", out.string(),
          "--checkpoint", checkpoint.string(), "--checkpoint-every", every, "--progress-every", "1000"};
}

pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(rc, 0) << "cannot start " << argv[0];
  return pid;
}

int finish(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Resume, AKilledRunEndsWithTheRecordingOfAnUninterruptedOne) {
  for (const char* f : {"whole.h5", "killed.h5", "killed.checkpoint", "whole.checkpoint"}) fs::remove(f);
  ASSERT_EQ(finish(start(arguments("0.8kN", "whole.h5", "whole.checkpoint", "0"), "whole.log")), 0)
      << text_of("whole.log");

  const pid_t pid = start(arguments("0.8kN", "killed.h5", "killed.checkpoint", "2000"), "killed.log");
  const auto started = std::chrono::steady_clock::now();
  while (!fs::exists("killed.checkpoint") && std::chrono::steady_clock::now() - started < std::chrono::minutes(5))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(10));  // likely between two checkpoints
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  ASSERT_EQ(finish(pid), -SIGKILL);
  ASSERT_TRUE(fs::exists("killed.checkpoint"));
  ASSERT_FALSE(fs::exists("killed.h5")) << "the run finished before it was killed: the test proves nothing";

  // A different plan must not continue from this checkpoint.
  EXPECT_NE(finish(start(arguments("1.2kN", "killed.h5", "killed.checkpoint", "2000"), "refused.log")), 0);
  EXPECT_NE(text_of("refused.log").find("another test plan"), std::string::npos) << text_of("refused.log");
  EXPECT_FALSE(fs::exists("killed.h5"));

  ASSERT_EQ(finish(start(arguments("0.8kN", "killed.h5", "killed.checkpoint", "2000"), "resumed.log")), 0)
      << text_of("resumed.log");
  EXPECT_NE(text_of("resumed.log").find("resuming from"), std::string::npos);
  EXPECT_FALSE(fs::exists("killed.checkpoint"));  // removed once the recording is written
  const Recording whole = read_hdf5("whole.h5"), resumed = read_hdf5("killed.h5");
  EXPECT_GT(whole.length(), 10u);
  for (const Channel& c : whole.channels()) EXPECT_EQ(resumed.channel(c.name), c) << c.name;
  EXPECT_EQ(resumed.meta, whole.meta);
}

}  // namespace
}  // namespace ballast::dem
