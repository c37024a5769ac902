// Turns the recordings (Zenodo or surrogate) into results-schema HDF5 files.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "ballast/atomic_file.h"
#include "ballast/config.h"
#include "ballast/data/parse_recording.h"
#include "ballast/data/progress.h"
#include "ballast/data/source.h"
#include "ballast/version.h"

namespace {

std::string output_name(const ballast::data::ManifestFile& f) {
  char name[128];
  if (f.test_kind == ballast::TestKind::compression)
    std::snprintf(name, sizeof name, "%s-compression-%02d.h5", f.ballast.c_str(), f.repeat);
  else
    std::snprintf(name, sizeof name, "%s-shear-%gkN-%d.h5", f.ballast.c_str(), f.normal_load / 1e3, f.repeat);
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Parse the recordings named by a manifest into results-schema HDF5 files plus index.json. "
               "The source (zenodo, surrogate or auto) is recordings.source of the configuration unless "
               "--source is given; surrogate recordings stay flagged as such in every output."};
  std::string config = "config/paper.json", source_name, zenodo_manifest = "data/manifest.json",
              surrogate_manifest = "data/surrogate/manifest.json", cache = "data/zenodo", out;
  app.add_option("--config", config, "study configuration")->capture_default_str();
  app.add_option("--source", source_name, "zenodo | surrogate | auto (overrides the configuration)")
      ->check(CLI::IsMember({"zenodo", "surrogate", "auto"}));
  app.add_option("--manifest", zenodo_manifest, "manifest of the Zenodo files")->capture_default_str();
  app.add_option("--surrogate-manifest", surrogate_manifest, "manifest of the surrogate set")->capture_default_str();
  app.add_option("--cache", cache, "Zenodo download cache")->capture_default_str();
  app.add_option("--out", out, "output directory")->required();
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "no progress output");
  CLI11_PARSE(app, argc, argv);
  try {
    namespace d = ballast::data;
    const ballast::Study study = ballast::load_study(config);
    d::SourceSettings settings;
    settings.fetch.location = {study.recordings.zenodo_base_url, std::to_string(study.recordings.record)};
    settings.fetch.cache_dir = cache;
    settings.fetch.log = quiet ? nullptr : &std::cerr;
    settings.zenodo_manifest = zenodo_manifest;
    settings.surrogate_manifest = surrogate_manifest;
    settings.auto_timeout_s = study.recordings.timeout;
    const d::RecordingSource source =
        d::recording_source_from_string(source_name.empty() ? study.recordings.source : source_name);
    const d::SelectedRecordings selected = d::select_recordings(source, settings);
    if (!selected.warning.empty()) std::cerr << "parse-recordings: WARNING: " << selected.warning << "\n";

    std::filesystem::create_directories(out);
    nlohmann::json index = {{"source", d::to_string(selected.used)}, {"manifest", selected.manifest.file.string()},
                            {"recordings", nlohmann::json::array()}};
    d::ProgressBar bar(quiet ? nullptr : &std::cerr, "parse-recordings");
    std::size_t done = 0;
    for (const d::ManifestFile& f : selected.manifest.files) {
      ballast::Recording rec = d::parse_recording(f, selected.manifest);
      rec.meta.code_version = ballast::code_version();
      const std::string name = output_name(f);
      ballast::write_hdf5(rec, std::filesystem::path(out) / name);
      index["recordings"].push_back({{"file", name}, {"from", f.path.generic_string()},
                                     {"source", ballast::to_string(rec.meta.source)}, {"ballast", f.ballast},
                                     {"test_kind", ballast::to_string(f.test_kind)}, {"normal_load", f.normal_load},
                                     {"repeat", f.repeat}});
      bar.update(++done, selected.manifest.files.size());
    }
    bar.finish();
    ballast::write_text_atomically(std::filesystem::path(out) / "index.json", index.dump(2) + "\n");
    std::cerr << "parse-recordings: " << done << " " << (selected.used == d::RecordingSource::surrogate ? "SURROGATE " : "")
              << "recordings into " << out << "\n";
  } catch (const std::exception& e) {
    std::cerr << "parse-recordings: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
