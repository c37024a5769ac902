// Every test process works in a temporary folder of its own, removed when its tests end: TMPDIR
// (which std::filesystem::temp_directory_path and the programs the tests start read) and
// TEST_TMPDIR (GoogleTest's TempDir) point into it. Without it, each run of the suite left some
// 300 folders named after their processes in /tmp.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace {

class ScratchEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / "ballast-test-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) GTEST_FAIL() << "cannot make a scratch folder from " << pattern;
    dir_ = pattern;
    // mkdtemp's 0700 is too tight for daemons the tests start as other users (munged wants every
    // folder on its socket's path open to all).
    std::filesystem::permissions(dir_, std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                                           std::filesystem::perms::group_exec | std::filesystem::perms::others_read |
                                           std::filesystem::perms::others_exec);
    ::setenv("TMPDIR", dir_.c_str(), 1);
    ::setenv("TEST_TMPDIR", (dir_.string() + "/").c_str(), 1);
  }
  void TearDown() override {
    std::error_code ignored;  // a test that left a file open must not fail the run here
    if (!dir_.empty()) std::filesystem::remove_all(dir_, ignored);
  }

 private:
  std::filesystem::path dir_;
};

[[maybe_unused]] ::testing::Environment* const kScratch = ::testing::AddGlobalTestEnvironment(new ScratchEnvironment);

}  // namespace
