#pragma once
// The runner's state: one append-only text log (.flow/journal), like Ninja's .ninja_log. Every
// change is one line written with a single write(), so a runner killed at any instant leaves at
// worst a torn last line, which loading ignores. A job whose last line says "started" is
// incomplete and runs again. The log is rewritten (temp file + rename) once it holds mostly
// superseded lines.
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "flow/disk.h"
#include "flow/hash.h"

namespace flow {

// A file's identity when its content hash was taken.
struct FileRecord {
  FileStat stat;
  Digest hash{};
};

struct JobRecord {
  enum class Status { Done, Started, Failed };
  Status status = Status::Started;
  std::uint64_t run = 0;
  Digest signature{};
  double wall_s = 0;
  std::vector<std::pair<std::string, Digest>> outputs;
  std::string provenance;  // JSON object, kept as text until someone asks
};

class Journal {
 public:
  // Loads `path` if it exists. Appending needs open_for_append().
  explicit Journal(std::string path);
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  ~Journal();

  void open_for_append();
  bool writable() const { return fd_ >= 0; }

  const JobRecord* job(const std::string& key) const;
  // The last Done record of `key`, even if a later start or failure superseded it.
  const JobRecord* last_done(const std::string& key) const;
  const FileRecord* file(const std::string& path) const;
  const std::unordered_map<std::string, JobRecord>& jobs() const { return jobs_; }
  std::uint64_t last_run() const { return last_run_; }
  std::size_t lines() const { return lines_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  std::uint64_t begin_run(const std::string& host, long pid, double time);
  void started(const std::string& key, std::uint64_t run, double time);
  void failed(const std::string& key, std::uint64_t run, int exit_status);
  void done(const std::string& key, JobRecord record, const std::vector<FileRecord>& output_files);
  void file_hashed(const std::string& path, const FileRecord& record);

  // Rewrites the log with only the live lines when superseded lines dominate.
  void compact_if_needed();

 private:
  void load();
  void parse_line(std::string_view line);
  void append(const std::string& line);
  std::string serialize_live() const;

  std::string path_;
  int fd_ = -1;
  std::unordered_map<std::string, JobRecord> jobs_;
  std::unordered_map<std::string, JobRecord> done_;  // last Done per key, when jobs_ has a later state
  std::unordered_map<std::string, FileRecord> files_;
  std::uint64_t last_run_ = 0;
  std::size_t lines_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace flow
