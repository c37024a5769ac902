#pragma once
// Current content digests of the graph's files. A file is re-read only when its (dev, inode, size,
// mtime) differ from the journal's record, so a no-op run stats files but reads none, and touching
// a file without changing it costs one hash and reruns nothing.
#include <optional>
#include <vector>

#include "flow/disk.h"
#include "flow/graph.h"
#include "flow/journal.h"

namespace flow {

class FileHashes {
 public:
  FileHashes(const Graph& graph, Journal& journal, Disk& disk);

  const FileStat& stat(FileId file);
  // A missing file answers with its last recorded digest (a temp file deleted after use), or none.
  std::optional<Digest> digest(FileId file);
  // After a job wrote `file`: remember what it wrote without reading it again.
  void set(FileId file, const FileRecord& record);
  void forget(FileId file);

 private:
  const Graph& graph_;
  Journal& journal_;
  Disk& disk_;
  std::vector<std::uint8_t> have_stat_, have_digest_;
  std::vector<FileStat> stats_;
  std::vector<std::optional<Digest>> digests_;
};

}  // namespace flow
