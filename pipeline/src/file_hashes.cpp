#include "flow/file_hashes.h"

namespace flow {

FileHashes::FileHashes(const Graph& graph, Journal& journal, Disk& disk)
    : graph_(graph),
      journal_(journal),
      disk_(disk),
      have_stat_(graph.paths.size(), 0),
      have_digest_(graph.paths.size(), 0),
      stats_(graph.paths.size()),
      digests_(graph.paths.size()) {}

const FileStat& FileHashes::stat(FileId file) {
  if (!have_stat_[file]) {
    stats_[file] = disk_.stat(graph_.paths[file]);
    have_stat_[file] = 1;
  }
  return stats_[file];
}

std::optional<Digest> FileHashes::digest(FileId file) {
  if (have_digest_[file]) return digests_[file];
  const std::string& path = graph_.paths[file];
  const FileStat& st = stat(file);
  const FileRecord* rec = journal_.file(path);
  std::optional<Digest> out;
  if (!st.exists) {
    if (rec) out = rec->hash;
  } else if (rec && rec->stat.same_identity(st)) {
    out = rec->hash;
  } else {
    out = disk_.hash_file(path);
    if (out && journal_.writable()) journal_.file_hashed(path, FileRecord{st, *out});
  }
  digests_[file] = out;
  have_digest_[file] = 1;
  return out;
}

void FileHashes::set(FileId file, const FileRecord& record) {
  stats_[file] = record.stat;
  have_stat_[file] = 1;
  digests_[file] = record.hash;
  have_digest_[file] = 1;
}

void FileHashes::forget(FileId file) {
  have_stat_[file] = 0;
  have_digest_[file] = 0;
}

}  // namespace flow
