#pragma once
// The runner's only door to the file system. Graph building, planning and the journal go through
// it, so unit tests can swap in an in-memory disk and count what was stat'ed or read.
#include <cstdint>
#include <optional>
#include <string>

#include "flow/hash.h"

namespace flow {

struct FileStat {
  bool exists = false;
  bool regular = false;
  bool executable = false;
  std::uint64_t dev = 0;
  std::uint64_t inode = 0;
  std::uint64_t size = 0;
  std::int64_t mtime_ns = 0;
  // Same identity: if these agree, the content hash recorded for the file is still valid.
  bool same_identity(const FileStat& other) const {
    return exists == other.exists && dev == other.dev && inode == other.inode &&
           size == other.size && mtime_ns == other.mtime_ns;
  }
};

class Disk {
 public:
  virtual ~Disk() = default;
  virtual FileStat stat(const std::string& path) = 0;
  // Digest of the file's content; nullopt if it cannot be read.
  virtual std::optional<Digest> hash_file(const std::string& path) = 0;
  virtual std::optional<std::string> read_file(const std::string& path) = 0;
  // Writes under a temporary name and renames, so readers see the old or the new content only.
  virtual void write_file_atomically(const std::string& path, const std::string& content) = 0;
  virtual void make_parent_dirs(const std::string& path) = 0;
  // True if something was removed.
  virtual bool remove(const std::string& path) = 0;
  virtual void rename(const std::string& from, const std::string& to) = 0;
};

class RealDisk final : public Disk {
 public:
  FileStat stat(const std::string& path) override;
  std::optional<Digest> hash_file(const std::string& path) override;
  std::optional<std::string> read_file(const std::string& path) override;
  void write_file_atomically(const std::string& path, const std::string& content) override;
  void make_parent_dirs(const std::string& path) override;
  bool remove(const std::string& path) override;
  void rename(const std::string& from, const std::string& to) override;
};

}  // namespace flow
