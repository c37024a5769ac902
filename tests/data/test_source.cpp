// Source selection: zenodo, surrogate, and auto's fallback with a warning.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "ballast/data/error.h"
#include "ballast/data/md5.h"
#include "ballast/data/source.h"
#include "loopback_server.h"

namespace ballast::data::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kCsv = "Zeit [s];Kraft [kN];Weg [mm]\n0;0,5;0,01\n2;1,5;0,03\n";

class DataSource : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ballast-source-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    settings_.fetch.cache_dir = dir_ / "cache";
    settings_.fetch.backoff_initial_s = 0.001;
    settings_.zenodo_manifest = dir_ / "manifest.json";
    settings_.surrogate_manifest = fs::path(BALLAST_SOURCE_DIR) / "data" / "surrogate" / "manifest.json";
    settings_.auto_timeout_s = 2;
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write_zenodo_manifest(const json& files) {
    const json m = {{"schema", "ballast-data-manifest"}, {"version", 1},
                    {"sensor_positions", {{0.1, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}, {0.1, -0.1}}},
                    {"layouts", {{"c", {{"columns", {{{"header", "Zeit"}, {"quantity", "time"}},
                                                     {{"header", "Kraft"}, {"quantity", "normal_force"}},
                                                     {{"header", "Weg"}, {"quantity", "vertical_path"}}}}}}}},
                    {"files", files}};
    std::ofstream(settings_.zenodo_manifest) << m.dump(2);
  }

  fs::path dir_;
  SourceSettings settings_;
};

LoopbackServer one_file_zenodo() {
  return LoopbackServer([](const HttpRequest& r) {
    if (r.target == "/api/records/1423742")
      return HttpReply::text(200, json{{"files", {{{"key", "c1.csv"}, {"size", kCsv.size()}, {"checksum", "md5:" + md5_hex(kCsv)}}}}}.dump());
    if (r.target == "/api/records/1423742/files/c1.csv/content") return HttpReply::text(200, kCsv);
    return HttpReply::text(404, "");
  });
}

TEST_F(DataSource, NamesAreTheConfigurationValues) {
  EXPECT_EQ(recording_source_from_string("zenodo"), RecordingSource::zenodo);
  EXPECT_EQ(recording_source_from_string("surrogate"), RecordingSource::surrogate);
  EXPECT_EQ(recording_source_from_string("auto"), RecordingSource::automatic);
  EXPECT_THROW(recording_source_from_string("web"), DataError);
}

TEST_F(DataSource, SurrogateIsTheBundledSetAllFlagged) {
  const SelectedRecordings s = select_recordings(RecordingSource::surrogate, settings_);
  EXPECT_EQ(s.used, RecordingSource::surrogate);
  EXPECT_TRUE(s.warning.empty());
  EXPECT_EQ(s.manifest.files.size(), 36u);  // 2 ballasts x (9 compression + 3 x 3 shear)
  for (const auto& f : s.manifest.files) EXPECT_EQ(f.source, Source::surrogate);
}

TEST_F(DataSource, AutoFallsBackToTheSurrogateWithAWarning) {
  settings_.fetch.location = {"http://127.0.0.1:" + std::to_string(unused_loopback_port()), "1423742"};
  write_zenodo_manifest(json::array());
  const SelectedRecordings s = select_recordings(RecordingSource::automatic, settings_);
  EXPECT_EQ(s.used, RecordingSource::surrogate);
  EXPECT_NE(s.warning.find("cannot connect"), std::string::npos) << s.warning;
  EXPECT_NE(s.warning.find("SURROGATE"), std::string::npos) << s.warning;
}

TEST_F(DataSource, ZenodoWithoutAReachableServerIsAnError) {
  settings_.fetch.location = {"http://127.0.0.1:" + std::to_string(unused_loopback_port()), "1423742"};
  write_zenodo_manifest(json::array());
  EXPECT_THROW(select_recordings(RecordingSource::zenodo, settings_), DataError);
}

TEST_F(DataSource, ZenodoFilesThatTheManifestDoesNotMapAreAnError) {
  const LoopbackServer server = one_file_zenodo();
  settings_.fetch.location = {server.base_url(), "1423742"};
  write_zenodo_manifest(json::array());
  try {
    select_recordings(RecordingSource::zenodo, settings_);
    FAIL() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("maps none of the 1 files"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("c1.csv"), std::string::npos) << e.what();
  }
}

TEST_F(DataSource, ZenodoWithAMappedFileReadsFromTheCache) {
  const LoopbackServer server = one_file_zenodo();
  settings_.fetch.location = {server.base_url(), "1423742"};
  write_zenodo_manifest(json::array({{{"path", "c1.csv"}, {"source", "experiment"}, {"ballast", "calcite"},
                                      {"test_kind", "compression"}, {"repeat", 1}, {"layout", "c"}}}));
  const SelectedRecordings s = select_recordings(RecordingSource::zenodo, settings_);
  EXPECT_EQ(s.used, RecordingSource::zenodo);
  EXPECT_EQ(s.manifest.root, settings_.fetch.cache_dir);
  EXPECT_TRUE(fs::exists(s.manifest.root / "c1.csv"));
}

}  // namespace
}  // namespace ballast::data::testing
