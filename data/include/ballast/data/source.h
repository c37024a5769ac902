#pragma once
// Where the recordings come from: the Zenodo record, the bundled surrogate set, or "auto" (try
// Zenodo briefly, else the surrogate with a warning). Configured as recordings.source in
// config/paper.json, overridable with --source.
#include <filesystem>
#include <optional>
#include <string>

#include "ballast/data/fetcher.h"
#include "ballast/data/manifest.h"

namespace ballast::data {

enum class RecordingSource { zenodo, surrogate, automatic };
RecordingSource recording_source_from_string(const std::string& s);  // "zenodo" | "surrogate" | "auto"
std::string to_string(RecordingSource s);

struct SourceSettings {
  FetchOptions fetch;                       // base URL, record, cache directory
  std::filesystem::path zenodo_manifest;    // data/manifest.json: the column map of the real files
  std::filesystem::path surrogate_manifest; // data/surrogate/manifest.json
  double auto_timeout_s = 10;               // "auto": connect timeout of the single Zenodo try
};

struct SelectedRecordings {
  RecordingSource used = RecordingSource::surrogate;  // zenodo or surrogate, never automatic
  Manifest manifest;                                  // root points at the files
  std::string warning;                                // why "auto" fell back; empty otherwise
};

// zenodo: fetch (or use the cache), then the manifest with its root at the cache; DataError when
// the fetch fails or the manifest maps none of the fetched files. surrogate: the surrogate manifest.
SelectedRecordings select_recordings(RecordingSource source, const SourceSettings& settings);

}  // namespace ballast::data
