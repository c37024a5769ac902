#include <gtest/gtest.h>

#include "ballast/data/error.h"
#include "ballast/data/manifest.h"

namespace ballast::data {
namespace {

using nlohmann::json;

json minimal() {
  return {{"schema", "ballast-data-manifest"}, {"version", 1},
          {"sensor_positions", {{0.1, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}, {0.1, -0.1}}},
          {"layouts", {{"l", {{"columns", {{{"header", "Zeit"}, {"quantity", "time"}}}}}}}},
          {"files", {{{"path", "a.csv"}, {"source", "experiment"}, {"ballast", "calcite"}, {"test_kind", "shear"},
                      {"normal_load", "10 kN"}, {"repeat", 2}, {"layout", "l"}}}}};
}

std::string error_of(const json& doc) {
  try {
    parse_manifest(doc, "dir/manifest.json");
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DataManifest, ReadsEntriesWithSiLoads) {
  const Manifest m = parse_manifest(minimal(), "dir/manifest.json");
  ASSERT_EQ(m.files.size(), 1u);
  EXPECT_EQ(m.files[0].test_kind, TestKind::shear);
  EXPECT_DOUBLE_EQ(m.files[0].normal_load, 10000.0);
  EXPECT_EQ(m.files[0].repeat, 2);
  EXPECT_EQ(m.root, std::filesystem::path("dir"));
  EXPECT_DOUBLE_EQ(m.sensor_positions[1][0], -0.1);
}

TEST(DataManifest, RoundTripsThroughJson) {
  const Manifest m = parse_manifest(minimal(), "dir/manifest.json");
  const Manifest again = parse_manifest(to_json(m), "dir/manifest.json");
  EXPECT_EQ(again.files[0].normal_load, m.files[0].normal_load);
  EXPECT_EQ(again.files[0].layout, "l");
  EXPECT_EQ(again.layouts.at("l").columns.size(), 1u);
}

TEST(DataManifest, ErrorsNameTheJsonPath) {
  json j = minimal();
  j["files"][0]["normal_load"] = "10 bananas";
  EXPECT_EQ(error_of(j), "dir/manifest.json: /files/0/normal_load: expected a force such as \"10 kN\", got \"10 bananas\"");
  j = minimal();
  j["files"][0]["layout"] = "nope";
  EXPECT_EQ(error_of(j), "dir/manifest.json: /files/0/layout: no layout named 'nope' under /layouts");
  j = minimal();
  j["layouts"]["l"]["columns"][0]["quantity"] = "speed";
  EXPECT_NE(error_of(j).find("/layouts/l/columns/0/quantity: unknown quantity 'speed'"), std::string::npos);
  j = minimal();
  j["layouts"]["l"]["columns"][0]["unit"] = "kp";
  EXPECT_EQ(error_of(j), "dir/manifest.json: /layouts/l/columns/0/unit: unknown unit 'kp' for time");
  j = minimal();
  j["files"][0].erase("repeat");
  EXPECT_EQ(error_of(j), "dir/manifest.json: /files/0: missing key 'repeat'");
  j = minimal();
  j["files"][0]["normal_load"] = 0;
  EXPECT_NE(error_of(j).find("a shear test needs a positive normal load"), std::string::npos);
  j = minimal();
  j["sensor_positions"].erase(0);
  EXPECT_NE(error_of(j).find("/sensor_positions: expected four"), std::string::npos);
  j = minimal();
  j["schema"] = "other";
  EXPECT_NE(error_of(j).find("/schema"), std::string::npos);
}

TEST(DataManifest, TheZenodoManifestAndTheBundledSurrogateManifestLoad) {
  const auto root = std::filesystem::path(BALLAST_SOURCE_DIR) / "data";
  EXPECT_NO_THROW(load_manifest(root / "manifest.json"));
  EXPECT_EQ(load_manifest(root / "surrogate" / "manifest.json").files.size(), 36u);
}

}  // namespace
}  // namespace ballast::data
