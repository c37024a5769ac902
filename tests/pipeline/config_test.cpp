// Config merging and --config overrides.
#include <gtest/gtest.h>

#include "flow/config.h"
#include "flow/error.h"
#include "memory_disk.h"

namespace flow {
namespace {

using nlohmann::json;

TEST(FlowConfig, OverridesParseJsonOrFallBackToString) {
  json c = json::parse(R"({"materials": {"K": {"E": 3e10, "nu": 0.2}}})");
  apply_override(c, "materials.K.E=2.8e10");
  apply_override(c, "profile=quick");
  apply_override(c, "repeat_ids=[0,1]");
  apply_override(c, "new.deep.key=28 GPa");
  EXPECT_DOUBLE_EQ(c["materials"]["K"]["E"].get<double>(), 2.8e10);
  EXPECT_DOUBLE_EQ(c["materials"]["K"]["nu"].get<double>(), 0.2) << "siblings survive";
  EXPECT_EQ(c["profile"], "quick");
  EXPECT_EQ(c["repeat_ids"], json({0, 1}));
  EXPECT_EQ(c["new"]["deep"]["key"], "28 GPa");
  EXPECT_THROW(apply_override(c, "novalue"), Error);
  EXPECT_THROW(apply_override(c, "profile.x=1"), Error) << "profile is a string, not an object";
}

TEST(FlowConfig, MergeIsDeepForObjectsOnly) {
  json base = json::parse(R"({"a": {"x": 1, "y": 2}, "l": [1, 2]})");
  merge_into(base, json::parse(R"({"a": {"y": 3}, "l": [9]})"));
  EXPECT_EQ(base, json::parse(R"({"a": {"x": 1, "y": 3}, "l": [9]})"));
}

TEST(FlowConfig, InvalidJsonReportsLineAndColumn) {
  testing::MemoryDisk disk;
  disk.write("c.json", "{\n  \"a\": 1,\n  \"b\": ]\n}");
  try {
    load_json_file(disk, "c.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 11), "c.json:3:8:") << e.what();
  }
  EXPECT_THROW(load_json_file(disk, "missing.json"), Error);
}

}  // namespace
}  // namespace flow
