#include "flow/journal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>

#include "flow/error.h"

namespace flow {

namespace {

constexpr std::string_view kHeader = "# flow journal 1";

std::string escape(std::string_view text) {
  if (text.find_first_of("\\\t\n") == std::string_view::npos) return std::string(text);
  std::string out;
  for (char c : text) {
    if (c == '\\') out += "\\\\";
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out;
}

std::string unescape(std::string_view text) {
  if (text.find('\\') == std::string_view::npos) return std::string(text);
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) {
      char e = text[++i];
      out += e == 't' ? '\t' : e == 'n' ? '\n' : e;
    } else {
      out += text[i];
    }
  }
  return out;
}

struct Fields {
  std::vector<std::string_view> f;
  void split(std::string_view line) {
    f.clear();
    std::size_t start = 0;
    for (;;) {
      std::size_t tab = line.find('\t', start);
      f.push_back(line.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start));
      if (tab == std::string_view::npos) break;
      start = tab + 1;
    }
  }
};

template <class T>
bool number(std::string_view s, T& out) {
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Builds one record line; appending (rather than "a" + b chains) also sidesteps GCC 12's bogus
// -Wrestrict on std::string operator+.
std::string tabbed(std::initializer_list<std::string_view> fields) {
  std::string out;
  for (auto f : fields) {
    if (!out.empty()) out += '\t';
    out += f;
  }
  return out;
}

std::string stat_fields(const FileStat& st) {
  return tabbed({std::to_string(st.dev), std::to_string(st.inode), std::to_string(st.size), std::to_string(st.mtime_ns)});
}

bool parse_file_fields(const std::vector<std::string_view>& f, std::size_t at, FileRecord& rec) {
  if (f.size() < at + 5) return false;
  rec.stat.exists = true;
  rec.stat.regular = true;
  auto hash = digest_from_hex(f[at + 4]);
  if (!hash) return false;
  rec.hash = *hash;
  return number(f[at], rec.stat.dev) && number(f[at + 1], rec.stat.inode) && number(f[at + 2], rec.stat.size) &&
         number(f[at + 3], rec.stat.mtime_ns);
}

std::string time_text(double t) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, t, std::chars_format::fixed, 3);
  return std::string(buf, r.ptr);
}

std::string done_line(const std::string& key, const JobRecord& rec, const std::vector<FileRecord>& files) {
  std::string line = tabbed({"D", escape(key), std::to_string(rec.run), to_hex(rec.signature), time_text(rec.wall_s),
                             std::to_string(rec.outputs.size())});
  for (std::size_t i = 0; i < rec.outputs.size(); ++i)
    line += '\t' + tabbed({escape(rec.outputs[i].first), stat_fields(files[i].stat), to_hex(rec.outputs[i].second)});
  line += '\t';
  line += rec.provenance;
  return line;
}

}  // namespace

Journal::Journal(std::string path) : path_(std::move(path)) { load(); }

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::load() {
  int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  struct stat st {};
  std::string text(::fstat(fd, &st) == 0 ? static_cast<std::size_t>(st.st_size) : 0, '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(got);
  std::string_view all(text);
  // A job usually has two lines (started, done) and one file per output: size the tables once.
  std::size_t line_count = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  jobs_.reserve(line_count / 2);
  files_.reserve(line_count / 2);
  std::size_t start = 0;
  while (start < all.size()) {
    std::size_t end = all.find('\n', start);
    if (end == std::string_view::npos) break;  // torn last line of a killed runner: never trusted
    parse_line(all.substr(start, end - start));
    start = end + 1;
  }
}

void Journal::parse_line(std::string_view line) {
  ++lines_;
  if (line.empty() || line[0] == '#') return;
  static thread_local Fields fields;  // reused: one allocation for the whole log, not one per line
  fields.split(line);
  const auto& f = fields.f;
  bool ok = false;
  switch (line[0]) {
    case 'R':
      ok = f.size() >= 2 && number(f[1], last_run_);
      break;
    case 'S':
    case 'F': {
      JobRecord rec;
      ok = f.size() >= 3 && number(f[2], rec.run);
      if (!ok) break;
      std::string key = unescape(f[1]);
      rec.status = line[0] == 'S' ? JobRecord::Status::Started : JobRecord::Status::Failed;
      auto& slot = jobs_[key];
      if (slot.status == JobRecord::Status::Done) done_[key] = std::move(slot);
      slot = std::move(rec);
      break;
    }
    case 'D': {
      JobRecord rec;
      rec.status = JobRecord::Status::Done;
      std::size_t n = 0;
      auto sig = f.size() >= 7 ? digest_from_hex(f[3]) : std::nullopt;
      ok = sig && number(f[2], rec.run) && number(f[4], rec.wall_s) && number(f[5], n) && f.size() == 7 + 6 * n;
      if (!ok) break;
      rec.signature = *sig;
      for (std::size_t i = 0; i < n && ok; ++i) {
        std::size_t at = 6 + 6 * i;
        FileRecord file;
        ok = parse_file_fields(f, at + 1, file);
        std::string path = unescape(f[at]);
        rec.outputs.emplace_back(path, file.hash);
        files_[path] = file;
      }
      rec.provenance = std::string(f.back());
      std::string key = unescape(f[1]);
      done_.erase(key);
      jobs_[key] = std::move(rec);
      break;
    }
    case 'H': {
      FileRecord file;
      ok = parse_file_fields(f, 2, file);
      if (ok) files_[unescape(f[1])] = file;
      break;
    }
    default: break;
  }
  if (!ok) warnings_.push_back(path_ + ":" + std::to_string(lines_) + ": ignoring a malformed journal line");
}

const JobRecord* Journal::job(const std::string& key) const {
  auto it = jobs_.find(key);
  return it == jobs_.end() ? nullptr : &it->second;
}

const JobRecord* Journal::last_done(const std::string& key) const {
  const JobRecord* rec = job(key);
  if (rec && rec->status == JobRecord::Status::Done) return rec;
  auto it = done_.find(key);
  return it == done_.end() ? nullptr : &it->second;
}

const FileRecord* Journal::file(const std::string& path) const {
  auto it = files_.find(path);
  return it == files_.end() ? nullptr : &it->second;
}

void Journal::open_for_append() {
  if (fd_ >= 0) return;
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ec);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path_ + ": cannot open the journal for writing: " + std::strerror(errno));
  if (lines_ == 0) append(std::string(kHeader));
}

void Journal::append(const std::string& line) {
  if (fd_ < 0) throw Error(path_ + ": internal error: journal written without open_for_append()");
  std::string data = line + "\n";
  // One write() per record: a kill can tear only the last line, which load() ignores.
  std::size_t done = 0;
  while (done < data.size()) {
    ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(path_ + ": cannot append to the journal: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  ++lines_;
}

std::uint64_t Journal::begin_run(const std::string& host, long pid, double time) {
  ++last_run_;
  append(tabbed({"R", std::to_string(last_run_), time_text(time), std::to_string(pid), escape(host)}));
  return last_run_;
}

void Journal::started(const std::string& key, std::uint64_t run, double time) {
  append(tabbed({"S", escape(key), std::to_string(run), time_text(time)}));
  JobRecord rec;
  rec.run = run;
  auto& slot = jobs_[key];
  if (slot.status == JobRecord::Status::Done) done_[key] = std::move(slot);
  slot = std::move(rec);
}

void Journal::failed(const std::string& key, std::uint64_t run, int exit_status) {
  append(tabbed({"F", escape(key), std::to_string(run), std::to_string(exit_status)}));
  JobRecord rec;
  rec.status = JobRecord::Status::Failed;
  rec.run = run;
  auto& slot = jobs_[key];
  if (slot.status == JobRecord::Status::Done) done_[key] = std::move(slot);
  slot = std::move(rec);
}

void Journal::done(const std::string& key, JobRecord record, const std::vector<FileRecord>& output_files) {
  std::vector<FileRecord> files;
  for (std::size_t i = 0; i < record.outputs.size(); ++i) {
    files_[record.outputs[i].first] = output_files[i];
    files.push_back(output_files[i]);
  }
  append(done_line(key, record, files));
  record.status = JobRecord::Status::Done;
  done_.erase(key);
  jobs_[key] = std::move(record);
}

void Journal::file_hashed(const std::string& path, const FileRecord& record) {
  append(tabbed({"H", escape(path), stat_fields(record.stat), to_hex(record.hash)}));
  files_[path] = record;
}

std::string Journal::serialize_live() const {
  std::string out(kHeader);
  out += '\n';
  out += tabbed({"R", std::to_string(last_run_), "0", "0", "-"});
  out += '\n';
  auto current_files = [&](const JobRecord& rec) {
    std::vector<FileRecord> files;
    for (const auto& [path, hash] : rec.outputs) {
      const FileRecord* file = this->file(path);
      files.push_back(file ? *file : FileRecord{});
    }
    return files;
  };
  auto line = [&](std::string text) {
    out += text;
    out += '\n';
  };
  for (const auto& [key, rec] : done_) line(done_line(key, rec, current_files(rec)));
  for (const auto& [key, rec] : jobs_) {
    if (rec.status == JobRecord::Status::Done) line(done_line(key, rec, current_files(rec)));
    else line(tabbed({rec.status == JobRecord::Status::Started ? "S" : "F", escape(key), std::to_string(rec.run), "0"}));
  }
  for (const auto& [path, file] : files_) line(tabbed({"H", escape(path), stat_fields(file.stat), to_hex(file.hash)}));
  return out;
}

void Journal::compact_if_needed() {
  std::size_t live = 2 + jobs_.size() + done_.size() + files_.size();
  if (lines_ < 1000 || lines_ < 3 * live) return;
  std::string text = serialize_live();
  std::string tmp = path_ + ".compact";
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return;  // compaction is an optimisation; the old log stays valid
  bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  ::close(fd);
  if (!ok || ::rename(tmp.c_str(), path_.c_str()) != 0) {
    ::unlink(tmp.c_str());
    return;
  }
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC, 0644);
  }
  lines_ = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace flow
