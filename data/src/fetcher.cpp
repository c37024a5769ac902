#include "ballast/data/fetcher.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <ostream>
#include <thread>

#include "ballast/atomic_file.h"
#include "ballast/data/error.h"
#include "ballast/data/md5.h"
#include "ballast/data/progress.h"

namespace ballast::data {

namespace fs = std::filesystem;

namespace {

fs::path record_json_path(const fs::path& cache, const RecordLocation& at) {
  return cache / ("record-" + at.record_id + ".json");
}

nlohmann::json parse_json(const std::string& text, const std::string& where) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw DataError(where + ": not valid JSON: " + e.what());
  }
}

bool retryable_status(long status) { return status == 429 || (status >= 500 && status <= 599); }

// Appends to <key>.part, hashing as it goes; truncates when the server ignores the range.
class PartFile : public BodySink {
 public:
  PartFile(fs::path path, std::uint64_t resume_from) : path_(std::move(path)), size_(resume_from) {
    if (resume_from > 0) {
      std::ifstream in(path_, std::ios::binary);
      std::vector<char> chunk(1 << 16);
      std::uint64_t left = resume_from;
      while (left > 0 && in.read(chunk.data(), std::streamsize(std::min<std::uint64_t>(left, chunk.size())))) {
        md5_.update(chunk.data(), std::size_t(in.gcount()));
        left -= std::uint64_t(in.gcount());
      }
      if (left > 0) throw DataError(path_.string() + ": cannot re-read the partial download");
    }
    file_ = std::fopen(path_.string().c_str(), resume_from > 0 ? "ab" : "wb");
    if (!file_) throw DataError(path_.string() + ": cannot open for writing: " + std::strerror(errno));
  }
  ~PartFile() override { close(); }

  bool begin(long status) override {
    if (status == 206 || size_ == 0) return true;
    // A full 200 answer to a range request: start over.
    file_ = std::freopen(path_.string().c_str(), "wb", file_);
    if (!file_) {
      write_errno_ = errno;
      return false;
    }
    md5_ = Md5();
    size_ = 0;
    return true;
  }
  bool write(const char* bytes, std::size_t n) override {
    if (std::fwrite(bytes, 1, n, file_) != n) {
      write_errno_ = errno;
      return false;
    }
    md5_.update(bytes, n);
    size_ += n;
    return true;
  }
  // Flushes; false (with errno kept) when the data did not reach the disk.
  bool close() {
    if (!file_) return write_errno_ == 0;
    const bool ok = std::fflush(file_) == 0;
    if (!ok && write_errno_ == 0) write_errno_ = errno;
    std::fclose(file_);
    file_ = nullptr;
    return ok && write_errno_ == 0;
  }
  std::uint64_t size() const { return size_; }
  std::string digest() { return md5_.hex_digest(); }
  std::string write_error() const { return std::strerror(write_errno_); }

 private:
  fs::path path_;
  std::FILE* file_ = nullptr;
  Md5 md5_;
  std::uint64_t size_;
  int write_errno_ = 0;
};

class Fetcher {
 public:
  explicit Fetcher(const FetchOptions& o) : o_(o), client_(o.http) {}

  FetchResult run() {
    FetchResult result;
    result.record_json = record_json_path(o_.cache_dir, o_.location);
    if (auto cached = verified_cache(o_.cache_dir, o_.location); !cached.empty()) {
      result.files = std::move(cached);
      result.from_cache = true;
      return result;
    }
    if (o_.offline)
      throw DataError(o_.cache_dir.string() + ": offline, and the cache of record " + o_.location.record_id +
                      " is missing or incomplete");
    fs::create_directories(o_.cache_dir);
    const std::string record_text = get_json(o_.location.record_url());
    const nlohmann::json record = parse_json(record_text, o_.location.record_url());
    std::vector<RecordFile> files = record_files(record, o_.location, o_.location.record_url());
    if (files.empty()) {
      const std::string listing_url = o_.location.files_url();
      files = record_files(parse_json(get_json(listing_url), listing_url), o_.location, listing_url);
    }
    if (files.empty()) throw DataError(o_.location.record_url() + ": the record lists no files");
    std::string manifest;
    for (const RecordFile& f : files) {
      result.files.push_back(download(f));
      manifest += f.md5 + "  " + f.key + "\n";
    }
    // Written last: their presence marks a complete cache.
    write_text_atomically(o_.cache_dir / "MANIFEST.md5", manifest);
    write_text_atomically(result.record_json, record_text);
    return result;
  }

 private:
  void say(const std::string& line) {
    if (o_.log) *o_.log << line << '\n' << std::flush;
  }

  void wait_before_retry(int attempt, const HttpResult& r, const std::string& url) {
    double seconds = std::min(o_.backoff_max_s, o_.backoff_initial_s * std::pow(2.0, attempt - 1));
    if (r.retry_after_s) seconds = std::min(o_.backoff_max_s, double(*r.retry_after_s));
    say("zenodo-fetch: " + url + ": " + describe(r) + "; retrying in " + std::to_string(seconds) + " s");
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  }

  [[noreturn]] void fail(const std::string& url, const HttpResult& r) {
    std::string message = url + ": " + describe(r);
    if (!r.error_body.empty()) message += " (" + r.error_body.substr(0, 200) + ")";
    throw DataError(message);
  }

  std::string get_json(const std::string& url) {
    for (int attempt = 1;; ++attempt) {
      std::string body;
      const HttpResult r = client_.get_text(url, body);
      if (r.failure == TransferFailure::none && r.status >= 200 && r.status < 300) return body;
      const bool transient = r.failure == TransferFailure::none ? retryable_status(r.status)
                                                                : r.failure == TransferFailure::timeout ||
                                                                      r.failure == TransferFailure::truncated;
      if (!transient || attempt >= o_.max_attempts) fail(url, r);
      wait_before_retry(attempt, r, url);
    }
  }

  FetchedFile download(const RecordFile& f) {
    const fs::path target = o_.cache_dir / f.key;
    const fs::path part = fs::path(target.string() + ".part");
    fs::create_directories(target.parent_path());
    std::string last_problem;
    for (const std::string& url : f.urls) {
      for (int attempt = 1;; ++attempt) {
        std::uint64_t resume = fs::is_regular_file(part) ? fs::file_size(part) : 0;
        if (f.size && resume >= *f.size) resume = 0;  // nothing to resume; a stale or oversized part
        PartFile sink(part, resume);
        ProgressBar bar(o_.log, f.key);
        const HttpResult r = client_.get(url, sink, resume, [&](std::uint64_t done, std::uint64_t total) {
          bar.update(resume + done, total ? resume + total : f.size.value_or(0));
        });
        bar.finish();
        const bool flushed = sink.close();
        if (r.failure == TransferFailure::write || !flushed)
          throw DataError(part.string() + ": cannot write (disk full?): " + sink.write_error());
        if (r.failure == TransferFailure::resolve || r.failure == TransferFailure::connect) fail(url, r);
        if (r.range_ignored) {  // the server cannot resume: drop the part and start over
          fs::remove(part);
          continue;
        }
        if (r.failure == TransferFailure::none && r.status == 404) {
          last_problem = url + ": HTTP 404";
          break;  // next candidate URL
        }
        if (r.failure == TransferFailure::none && r.status == 416) {
          fs::remove(part);
          continue;
        }
        const bool ok_status = r.failure == TransferFailure::none && r.status >= 200 && r.status < 300;
        const bool short_body = ok_status && f.size && sink.size() < *f.size;
        if (ok_status && !short_body) return accept(f, sink, part, target, url);
        const bool transient = short_body || r.failure == TransferFailure::truncated ||
                               r.failure == TransferFailure::timeout ||
                               (r.failure == TransferFailure::none && retryable_status(r.status));
        if (!transient) fail(url, r);
        if (attempt >= o_.max_attempts)
          throw DataError(url + ": " + (short_body ? "transfer ended early" : describe(r)) + " after " +
                          std::to_string(attempt) + " attempts; the partial file " + part.string() +
                          " is kept so that a later run resumes it");
        wait_before_retry(attempt, r, url);
      }
    }
    throw DataError(f.key + ": no download URL worked (" + last_problem + ")");
  }

  FetchedFile accept(const RecordFile& f, PartFile& sink, const fs::path& part, const fs::path& target,
                     const std::string& url) {
    const std::string md5 = sink.digest();
    if ((f.size && sink.size() != *f.size) || md5 != f.md5) {
      fs::remove(part);
      throw DataError(url + ": checksum mismatch for " + f.key + ": got " + std::to_string(sink.size()) +
                      " bytes with MD5 " + md5 + ", the record says " +
                      (f.size ? std::to_string(*f.size) : std::string("?")) + " bytes with MD5 " + f.md5 +
                      "; the download was deleted");
    }
    fs::rename(part, target);
    return {f.key, sink.size(), md5, target};
  }

  const FetchOptions& o_;
  HttpClient client_;
};

}  // namespace

std::vector<FetchedFile> verified_cache(const fs::path& cache_dir, const RecordLocation& at) {
  const fs::path json_path = record_json_path(cache_dir, at);
  if (!fs::exists(json_path) || !fs::exists(cache_dir / "MANIFEST.md5")) return {};
  std::ifstream in(json_path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<RecordFile> listed;
  try {
    listed = record_files(nlohmann::json::parse(text), at, json_path.string());
  } catch (const std::exception&) {
    return {};
  }
  // The record document may hold only a listing link; MANIFEST.md5 then has the names.
  if (listed.empty()) {
    std::ifstream manifest(cache_dir / "MANIFEST.md5");
    std::string md5, key;
    while (manifest >> md5 && std::getline(manifest >> std::ws, key)) listed.push_back({key, std::nullopt, md5, {}});
  }
  std::vector<FetchedFile> files;
  for (const RecordFile& f : listed) {
    const fs::path p = cache_dir / f.key;
    if (!fs::is_regular_file(p)) return {};
    const std::uint64_t size = fs::file_size(p);
    if (f.size && size != *f.size) return {};
    if (md5_file(p) != f.md5) return {};
    files.push_back({f.key, size, f.md5, p});
  }
  return files;
}

FetchResult fetch_record(const FetchOptions& options) { return Fetcher(options).run(); }

}  // namespace ballast::data
