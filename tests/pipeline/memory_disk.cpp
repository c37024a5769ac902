#include "memory_disk.h"

namespace flow::testing {

void MemoryDisk::write(const std::string& path, const std::string& content, bool executable) {
  files_[path] = File{content, next_inode_++, ++clock_, executable};
}

void MemoryDisk::touch(const std::string& path) { files_.at(path).mtime = ++clock_; }

FileStat MemoryDisk::stat(const std::string& path) {
  ++stats;
  FileStat st;
  auto it = files_.find(path);
  if (it == files_.end()) return st;
  st.exists = st.regular = true;
  st.executable = it->second.executable;
  st.dev = 1;
  st.inode = it->second.inode;
  st.size = it->second.content.size();
  st.mtime_ns = it->second.mtime;
  return st;
}

std::optional<Digest> MemoryDisk::hash_file(const std::string& path) {
  auto it = files_.find(path);
  if (it == files_.end()) return std::nullopt;
  ++hashes;
  return hash_bytes(it->second.content);
}

std::optional<std::string> MemoryDisk::read_file(const std::string& path) {
  auto it = files_.find(path);
  if (it == files_.end()) return std::nullopt;
  return it->second.content;
}

void MemoryDisk::rename(const std::string& from, const std::string& to) {
  files_[to] = files_.at(from);
  files_.erase(from);
}

}  // namespace flow::testing
