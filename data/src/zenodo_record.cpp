#include "ballast/data/zenodo_record.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "ballast/data/error.h"
#include "ballast/data/http.h"

namespace ballast::data {

namespace {

const nlohmann::json* member(const nlohmann::json& j, const char* a, const char* b) {
  if (j.contains(a)) return &j[a];
  if (j.contains(b)) return &j[b];
  return nullptr;
}

std::string lower_hex(std::string s, const std::string& where) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool hex = s.size() == 32 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isxdigit(c); });
  if (!hex) throw DataError(where + ": checksum '" + s + "' is not a 32-digit MD5");
  return s;
}

std::string md5_of(const nlohmann::json& entry, const std::string& where) {
  if (!entry.contains("checksum") || !entry["checksum"].is_string())
    throw DataError(where + ": no 'checksum' string; an MD5 is needed to accept the download");
  const std::string text = entry["checksum"];
  const auto colon = text.find(':');
  if (colon == std::string::npos) return lower_hex(text, where);
  const std::string algorithm = text.substr(0, colon);
  if (algorithm != "md5") throw DataError(where + ": checksum algorithm '" + algorithm + "', expected md5");
  return lower_hex(text.substr(colon + 1), where);
}

std::optional<std::uint64_t> size_of(const nlohmann::json& entry, const std::string& where) {
  const nlohmann::json* s = member(entry, "size", "filesize");
  if (!s || s->is_null()) return std::nullopt;
  if (!s->is_number_integer() || s->get<std::int64_t>() < 0)
    throw DataError(where + ": size must be a non-negative integer");
  return s->get<std::uint64_t>();
}

std::vector<std::string> urls_of(const nlohmann::json& entry, const std::string& key, const RecordLocation& at) {
  std::vector<std::string> urls;
  auto add = [&](const std::string& u) {
    if (!u.empty() && std::find(urls.begin(), urls.end(), u) == urls.end()) urls.push_back(u);
  };
  if (entry.contains("links") && entry["links"].is_object()) {
    const auto& links = entry["links"];
    if (links.contains("content") && links["content"].is_string()) add(links["content"]);
    // The transitional shape's self link names a file UUID that answers 404; only trust the
    // content and legacy bucket forms.
    if (links.contains("self") && links["self"].is_string()) {
      const std::string self = links["self"];
      if (self.ends_with("/content") || self.find("/api/files/") != std::string::npos) add(self);
    }
  }
  const std::string encoded = url_encode_segment(key);
  add(at.record_url() + "/files/" + encoded + "/content");
  add(at.base_url + "/records/" + at.record_id + "/files/" + encoded + "?download=1");
  return urls;
}

}  // namespace

bool is_safe_key(const std::string& key) {
  if (key.empty()) return false;
  const std::filesystem::path p(key);
  if (p.is_absolute() || p.has_root_name()) return false;
  return std::none_of(p.begin(), p.end(), [](const std::filesystem::path& part) { return part == ".."; });
}

std::vector<RecordFile> record_files(const nlohmann::json& doc, const RecordLocation& at, const std::string& where) {
  const nlohmann::json* list = nullptr;
  std::string list_name;
  if (doc.contains("files") && doc["files"].is_array()) {
    list = &doc["files"];
    list_name = "files";
  } else if (doc.contains("entries") && doc["entries"].is_array()) {
    list = &doc["entries"];
    list_name = "entries";
  }
  std::vector<RecordFile> files;
  if (!list) return files;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const auto& entry = (*list)[i];
    const std::string here = where + ": " + list_name + "[" + std::to_string(i) + "]";
    if (!entry.is_object()) throw DataError(here + ": expected an object");
    const nlohmann::json* name = member(entry, "key", "filename");
    if (!name || !name->is_string()) throw DataError(here + ": no 'key' or 'filename'");
    RecordFile f;
    f.key = *name;
    if (!is_safe_key(f.key)) throw DataError(here + ": unsafe file name '" + f.key + "'");
    f.size = size_of(entry, here);
    f.md5 = md5_of(entry, here);
    f.urls = urls_of(entry, f.key, at);
    files.push_back(std::move(f));
  }
  return files;
}

}  // namespace ballast::data
