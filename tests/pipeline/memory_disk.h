#pragma once
// An in-memory Disk: files with content, inode and mtime, and counters of what was read, so
// tests can check that unchanged files are never re-hashed.
#include <map>
#include <string>

#include "flow/disk.h"

namespace flow::testing {

class MemoryDisk final : public Disk {
 public:
  void write(const std::string& path, const std::string& content, bool executable = false);
  // Changes mtime only, like `touch`.
  void touch(const std::string& path);

  FileStat stat(const std::string& path) override;
  std::optional<Digest> hash_file(const std::string& path) override;
  std::optional<std::string> read_file(const std::string& path) override;
  void write_file_atomically(const std::string& path, const std::string& content) override { write(path, content); }
  void make_parent_dirs(const std::string&) override {}
  bool remove(const std::string& path) override { return files_.erase(path) > 0; }
  void rename(const std::string& from, const std::string& to) override;

  int hashes = 0;
  int stats = 0;

 private:
  struct File {
    std::string content;
    std::uint64_t inode;
    std::int64_t mtime;
    bool executable;
  };
  std::map<std::string, File> files_;
  std::uint64_t next_inode_ = 1;
  std::int64_t clock_ = 1000;
};

}  // namespace flow::testing
