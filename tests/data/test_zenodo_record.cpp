#include <gtest/gtest.h>

#include "ballast/data/error.h"
#include "ballast/data/zenodo_record.h"

namespace ballast::data {
namespace {

using nlohmann::json;
const RecordLocation kAt{"https://zenodo.org", "1423742"};

TEST(DataZenodoRecord, LegacyShape) {
  // Shape of ../shared/research/zenodo-data.md 2.2 (1): key, size, "md5:" checksum, bucket link.
  const json doc = {{"files", {{{"key", "a b.csv"}, {"size", 10}, {"checksum", "md5:46DB452E1D72171B1693B971207786B7"},
                                {"links", {{"self", "https://zenodo.org/api/files/bucket/a%20b.csv"}}}}}}};
  const auto files = record_files(doc, kAt, "record");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].key, "a b.csv");
  EXPECT_EQ(*files[0].size, 10u);
  EXPECT_EQ(files[0].md5, "46db452e1d72171b1693b971207786b7");
  const std::vector<std::string> urls = {"https://zenodo.org/api/files/bucket/a%20b.csv",
                                         "https://zenodo.org/api/records/1423742/files/a%20b.csv/content",
                                         "https://zenodo.org/records/1423742/files/a%20b.csv?download=1"};
  EXPECT_EQ(files[0].urls, urls);
}

TEST(DataZenodoRecord, TransitionalShapeIgnoresTheUuidSelfLink) {
  // Shape (2): filename, filesize, bare checksum, self link to a file UUID that answers 404.
  const json doc = {{"files", {{{"filename", "x.csv"}, {"filesize", 3}, {"checksum", "900150983cd24fb0d6963f7d28e17f72"},
                                {"links", {{"self", "https://zenodo.org/api/records/1423742/files/uuid"}}}}}}};
  const auto files = record_files(doc, kAt, "record");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].key, "x.csv");
  EXPECT_EQ(files[0].urls.front(), "https://zenodo.org/api/records/1423742/files/x.csv/content");
}

TEST(DataZenodoRecord, ListingEntries) {
  const json doc = {{"entries", {{{"key", "x.csv"}, {"checksum", "md5:900150983cd24fb0d6963f7d28e17f72"}}}}};
  const auto files = record_files(doc, kAt, "listing");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_FALSE(files[0].size.has_value());
}

TEST(DataZenodoRecord, BadEntriesNameThePlace) {
  const auto message = [](const json& entry) {
    try {
      record_files(json{{"files", {entry}}}, kAt, "rec.json");
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"size", 1}, {"checksum", "md5:900150983cd24fb0d6963f7d28e17f72"}}), "rec.json: files[0]: no 'key' or 'filename'");
  EXPECT_NE(message({{"key", "a"}}).find("no 'checksum'"), std::string::npos);
  EXPECT_NE(message({{"key", "a"}, {"checksum", "sha256:00"}}).find("algorithm 'sha256', expected md5"), std::string::npos);
  EXPECT_NE(message({{"key", "a"}, {"checksum", "md5:xyz"}}).find("not a 32-digit MD5"), std::string::npos);
  EXPECT_NE(message({{"key", "a"}, {"size", -4}, {"checksum", "md5:900150983cd24fb0d6963f7d28e17f72"}}).find("size"), std::string::npos);
}

TEST(DataZenodoRecord, SafeKeys) {
  EXPECT_TRUE(is_safe_key("data/calcite 1.csv"));
  EXPECT_FALSE(is_safe_key("../x"));
  EXPECT_FALSE(is_safe_key("a/../../x"));
  EXPECT_FALSE(is_safe_key("/etc/passwd"));
  EXPECT_FALSE(is_safe_key(""));
}

}  // namespace
}  // namespace ballast::data
