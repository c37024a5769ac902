#include "ballast/data/source.h"

#include <algorithm>

#include "ballast/data/error.h"

namespace ballast::data {

RecordingSource recording_source_from_string(const std::string& s) {
  if (s == "zenodo") return RecordingSource::zenodo;
  if (s == "surrogate") return RecordingSource::surrogate;
  if (s == "auto") return RecordingSource::automatic;
  throw DataError("recording source '" + s + "': expected zenodo, surrogate or auto");
}

std::string to_string(RecordingSource s) {
  switch (s) {
    case RecordingSource::zenodo: return "zenodo";
    case RecordingSource::surrogate: return "surrogate";
    case RecordingSource::automatic: return "auto";
  }
  return "?";
}

namespace {

SelectedRecordings from_zenodo(const FetchOptions& fetch, const std::filesystem::path& manifest_file) {
  const FetchResult fetched = fetch_record(fetch);
  SelectedRecordings out{RecordingSource::zenodo, load_manifest(manifest_file), ""};
  out.manifest.root = fetch.cache_dir;
  const auto mapped = [&](const FetchedFile& f) {
    return std::any_of(out.manifest.files.begin(), out.manifest.files.end(),
                       [&](const ManifestFile& m) { return m.path == f.key; });
  };
  if (std::none_of(fetched.files.begin(), fetched.files.end(), mapped)) {
    std::string names;
    for (const auto& f : fetched.files) names += (names.empty() ? "" : ", ") + f.key;
    throw DataError(manifest_file.string() + ": maps none of the " + std::to_string(fetched.files.size()) +
                    " files fetched into " + fetch.cache_dir.string() + " (" + names +
                    "); add them under /files (see data/README.md)");
  }
  for (const ManifestFile& m : out.manifest.files)
    if (m.source != Source::experiment)
      throw DataError(manifest_file.string() + ": " + m.path.string() + " is listed as " + to_string(m.source) +
                      "; Zenodo files are experiments");
  return out;
}

}  // namespace

SelectedRecordings select_recordings(RecordingSource source, const SourceSettings& settings) {
  if (source == RecordingSource::zenodo) return from_zenodo(settings.fetch, settings.zenodo_manifest);
  std::string warning;
  if (source == RecordingSource::automatic) {
    FetchOptions brief = settings.fetch;
    brief.max_attempts = 1;
    brief.http.connect_timeout_s = std::max(1L, long(settings.auto_timeout_s));
    try {
      return from_zenodo(brief, settings.zenodo_manifest);
    } catch (const DataError& e) {
      warning = std::string("recordings: Zenodo not used (") + e.what() +
                "); using the SURROGATE recordings, which are constructed, not measured";
    }
  }
  SelectedRecordings out{RecordingSource::surrogate, load_manifest(settings.surrogate_manifest), warning};
  for (const ManifestFile& m : out.manifest.files)
    if (m.source != Source::surrogate)
      throw DataError(settings.surrogate_manifest.string() + ": " + m.path.string() +
                      " is not flagged as a surrogate");
  return out;
}

}  // namespace ballast::data
