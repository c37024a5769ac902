#pragma once
// The file list of a Zenodo record, read from either JSON shape Zenodo has served:
//   legacy/current: {"key", "size", "checksum": "md5:<hex>", "links": {"self" | "content"}}
//   transitional (Oct 2023): {"filename", "filesize", "checksum": "<hex>", "links": {"self"}}
// and from the InvenioRDM listing /api/records/<id>/files ({"entries": [...]}).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ballast::data {

struct RecordFile {
  std::string key;                      // file name inside the record
  std::optional<std::uint64_t> size;    // bytes
  std::string md5;                      // lower-case hex
  std::vector<std::string> urls;        // download candidates, best first
};

struct RecordLocation {
  std::string base_url;   // e.g. https://zenodo.org (no trailing slash)
  std::string record_id;  // e.g. 1423742
  std::string record_url() const { return base_url + "/api/records/" + record_id; }
  std::string files_url() const { return record_url() + "/files"; }
};

// Files of a record document (`files` array) or of a listing document (`entries` array); an empty
// vector when the document has neither. Throws DataError naming `where` and the entry for an entry
// without a name, with a malformed size or without an MD5 checksum.
std::vector<RecordFile> record_files(const nlohmann::json& doc, const RecordLocation& at, const std::string& where);

// A key is used as a path below the cache: reject absolute paths and "..".
bool is_safe_key(const std::string& key);

}  // namespace ballast::data
