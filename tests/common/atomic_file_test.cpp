// Atomic writes: complete or absent, also when threads of one process write one target at once.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "ballast/atomic_file.h"

namespace ballast {
namespace {

std::filesystem::path scratch(const std::string& test) { return std::filesystem::path(std::getenv("TMPDIR")) / test; }

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(AtomicFile, AFailedWriteLeavesNeitherTargetNorTemporary) {
  const std::filesystem::path target = scratch("failed") / "failed.txt";
  EXPECT_THROW(write_atomically(target,
                                [](const std::filesystem::path& tmp) {
                                  std::ofstream(tmp) << "half";
                                  throw std::runtime_error("disk full");
                                }),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(target));
  EXPECT_TRUE(std::filesystem::is_empty(scratch("failed")));
}

TEST(AtomicFile, ThreadsWritingOneTargetAtOnceEachWriteTheirOwnTemporary) {
  // Four threads write the same file 200 times each, so that writes overlap. With one temporary
  // name per process, a second writer truncated the first's file under it or found it gone at the
  // rename, as the blind benchmark's generators did (335 of the 800 writes failed so).
  const std::filesystem::path target = scratch("shared") / "shared.txt";
  const std::string text(64 * 1024, 'x');
  std::vector<std::thread> threads;
  std::vector<int> failures(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 200; ++k) {
        try {
          write_text_atomically(target, text);
        } catch (const std::exception&) {
          ++failures[t];
        }
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(failures, std::vector<int>(4, 0));
  EXPECT_EQ(read(target), text);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(scratch("shared")), {}), 1);  // no temporary left
}

}  // namespace
}  // namespace ballast
