// The journal: round trip, torn last line ignored, superseded records, compaction.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "flow/journal.h"

namespace flow {
namespace {

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() / ("flow_journal_" + std::to_string(::getpid()) + "_" +
                                                     std::to_string(counter++));
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  static inline int counter = 0;
};

JobRecord done_record(std::uint64_t run, const std::string& out, const std::string& content) {
  JobRecord r;
  r.status = JobRecord::Status::Done;
  r.run = run;
  r.signature = hash_bytes("sig" + content);
  r.wall_s = 1.5;
  r.outputs = {{out, hash_bytes(content)}};
  r.provenance = R"({"command":"x"})";
  return r;
}

FileRecord file_record(const std::string& content) {
  FileRecord f;
  f.stat.exists = true;
  f.stat.dev = 1;
  f.stat.inode = 42;
  f.stat.size = content.size();
  f.stat.mtime_ns = 123456789;
  f.hash = hash_bytes(content);
  return f;
}

TEST(FlowJournal, RoundTripsJobsFilesAndRuns) {
  TempDir dir;
  std::string path = (dir.path / "journal").string();
  {
    Journal j(path);
    j.open_for_append();
    auto run = j.begin_run("host", 1, 0);
    j.started("a\tweird key", run, 0);
    j.done("a\tweird key", done_record(run, "out/a.txt", "A"), {file_record("A")});
    j.started("b", run, 0);
    j.file_hashed("src.txt", file_record("S"));
  }
  Journal j(path);
  EXPECT_EQ(j.last_run(), 1u);
  ASSERT_NE(j.job("a\tweird key"), nullptr);
  EXPECT_EQ(j.job("a\tweird key")->status, JobRecord::Status::Done);
  EXPECT_EQ(j.job("a\tweird key")->outputs[0].second, hash_bytes("A"));
  EXPECT_DOUBLE_EQ(j.job("a\tweird key")->wall_s, 1.5);
  EXPECT_EQ(j.job("b")->status, JobRecord::Status::Started) << "started, never finished: incomplete";
  ASSERT_NE(j.file("src.txt"), nullptr);
  EXPECT_EQ(j.file("src.txt")->stat.inode, 42u);
  EXPECT_EQ(j.file("out/a.txt")->hash, hash_bytes("A"));
  EXPECT_TRUE(j.warnings().empty());
}

TEST(FlowJournal, TornLastLineIsIgnoredAndLaterStartSupersedesDone) {
  TempDir dir;
  std::string path = (dir.path / "journal").string();
  {
    Journal j(path);
    j.open_for_append();
    j.done("a", done_record(1, "a.txt", "A"), {file_record("A")});
    j.started("a", 2, 0);
  }
  {
    std::ofstream(path, std::ios::app) << "D\ta\t2\tdeadbeef";  // a kill in mid-write: no newline
  }
  Journal j(path);
  EXPECT_EQ(j.job("a")->status, JobRecord::Status::Started);
  ASSERT_NE(j.last_done("a"), nullptr) << "the last completed record stays available for explanations";
  EXPECT_EQ(j.last_done("a")->run, 1u);
}

TEST(FlowJournal, CompactionKeepsTheLiveState) {
  TempDir dir;
  std::string path = (dir.path / "journal").string();
  {
    Journal j(path);
    j.open_for_append();
    for (int i = 0; i < 1500; ++i) j.done("a", done_record(static_cast<std::uint64_t>(i), "a.txt", std::to_string(i)),
                                          {file_record(std::to_string(i))});
    j.started("b", 7, 0);
    j.compact_if_needed();
    EXPECT_LT(j.lines(), 10u);
    j.started("c", 8, 0);  // still appendable after the rewrite
  }
  Journal j(path);
  EXPECT_EQ(j.job("a")->run, 1499u);
  EXPECT_EQ(j.job("a")->outputs[0].second, hash_bytes("1499"));
  EXPECT_EQ(j.job("b")->status, JobRecord::Status::Started);
  EXPECT_EQ(j.job("c")->status, JobRecord::Status::Started);
  EXPECT_TRUE(j.warnings().empty());
}

}  // namespace
}  // namespace flow
