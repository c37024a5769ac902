#pragma once
// Downloads a Zenodo record's files into a cache directory:
//   <cache>/record-<id>.json   the record document, kept for provenance (title, licence, version)
//   <cache>/MANIFEST.md5       "<md5>  <name>" lines (md5sum -c format)
//   <cache>/<key>              each file, accepted only when its size and MD5 match
// A file streams to <key>.part while its MD5 is computed; a broken transfer resumes from the
// .part where the server honours ranges. A second run with a complete cache sends no request.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "ballast/data/http.h"
#include "ballast/data/zenodo_record.h"

namespace ballast::data {

struct FetchOptions {
  RecordLocation location{"https://zenodo.org", "1423742"};
  std::filesystem::path cache_dir;
  int max_attempts = 5;             // per URL, for 429, 5xx and broken transfers
  double backoff_initial_s = 1.0;   // doubled after each failed attempt
  double backoff_max_s = 60.0;
  HttpOptions http;
  bool offline = false;             // use the cache only; fail if it is incomplete
  std::ostream* log = nullptr;      // progress bars and retry notices; nullptr = silent
};

struct FetchedFile {
  std::string key;
  std::uint64_t size = 0;
  std::string md5;
  std::filesystem::path path;
};

struct FetchResult {
  std::vector<FetchedFile> files;
  std::filesystem::path record_json;
  bool from_cache = false;  // true when no request was sent
};

// Throws DataError with what went wrong: network (DNS, connect), HTTP status, checksum or size
// mismatch (the bad file is deleted), or a write failure such as a full disk.
FetchResult fetch_record(const FetchOptions& options);

// The cache's files when the cache is complete and every MD5 matches; empty otherwise.
std::vector<FetchedFile> verified_cache(const std::filesystem::path& cache_dir, const RecordLocation& at);

}  // namespace ballast::data
