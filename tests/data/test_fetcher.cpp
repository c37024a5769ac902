// The Zenodo fetcher against a loopback server that plays Zenodo (support/loopback_server.h).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>

#include "ballast/data/error.h"
#include "ballast/data/fetcher.h"
#include "ballast/data/md5.h"
#include "loopback_server.h"

namespace ballast::data::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kRecord = "1423742";

// A data file big enough to be cut in the middle of a transfer.
std::string payload(const std::string& name, std::size_t size) {
  std::string s;
  for (std::size_t i = 0; s.size() < size; ++i) s += name + ";" + std::to_string(i) + ";" + std::to_string(i * 7 % 13) + "\n";
  s.resize(size);
  return s;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Files {
  std::map<std::string, std::string> content = {{"calcite_compression.csv", payload("cc", 200000)},
                                                {"kieselkalk shear.csv", payload("ks", 50000)}};
};

// The three shapes of the `files` array (see ../shared/research/zenodo-data.md section 2.2).
json legacy_record(const std::string& base, const Files& f) {
  json files = json::array();
  for (const auto& [key, body] : f.content)
    files.push_back({{"key", key}, {"size", body.size()}, {"checksum", "md5:" + md5_hex(body)},
                     {"links", {{"self", base + "/api/files/bucket-uuid/" + url_encode_segment(key)}}}});
  return {{"id", 1423742}, {"metadata", {{"title", "test record"}}}, {"files", files}};
}

json transitional_record(const std::string& base, const Files& f) {
  json files = json::array();
  for (const auto& [key, body] : f.content)
    files.push_back({{"filename", key}, {"filesize", body.size()}, {"checksum", md5_hex(body)}, {"id", "file-uuid"},
                     {"links", {{"self", base + "/api/records/" + kRecord + "/files/file-uuid"}}}});
  return {{"id", 1423742}, {"files", files}};
}

json current_record(const std::string& base, const Files& f) {
  json files = json::array();
  for (const auto& [key, body] : f.content)
    files.push_back({{"key", key}, {"size", body.size()}, {"checksum", "md5:" + md5_hex(body)},
                     {"links", {{"content", base + "/api/records/" + kRecord + "/files/" + url_encode_segment(key) + "/content"}}}});
  return {{"id", 1423742}, {"files", files}};
}

// Serves the record document and each file at the bucket and the content URL forms.
class FakeZenodo {
 public:
  std::function<json(const std::string& base)> record;
  std::function<std::optional<HttpReply>(const HttpRequest&, int nth_request_for_target)> override_reply;
  Files files;

  FakeZenodo() : server_([this](const HttpRequest& r) { return handle(r); }) {}
  std::string base() const { return server_.base_url(); }
  const LoopbackServer& server() const { return server_; }
  std::size_t count(const std::string& target) const {
    std::size_t n = 0;
    for (const auto& r : server_.requests()) n += r.target == target;
    return n;
  }

 private:
  HttpReply handle(const HttpRequest& r) {
    const int nth = ++seen_[r.target];
    if (override_reply)
      if (auto reply = override_reply(r, nth)) return *reply;
    if (r.target == "/api/records/" + kRecord) return HttpReply::text(200, record(base()).dump());
    for (const auto& [key, body] : files.content) {
      const std::string k = url_encode_segment(key);
      if (r.target == "/api/files/bucket-uuid/" + k || r.target == "/api/records/" + kRecord + "/files/" + k + "/content")
        return {200, {}, body, std::nullopt, true};
    }
    return HttpReply::text(404, "{\"status\": 404}");
  }

  std::map<std::string, int> seen_;
  LoopbackServer server_;
};

class DataFetcher : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = fs::temp_directory_path() / ("ballast-fetch-" + std::to_string(::getpid()) + "-" +
                                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(cache_);
  }
  void TearDown() override { fs::remove_all(cache_); }

  FetchOptions options(const FakeZenodo& z) const {
    FetchOptions o;
    o.location = {z.base(), kRecord};
    o.cache_dir = cache_;
    o.max_attempts = 3;
    o.backoff_initial_s = 0.001;
    o.backoff_max_s = 0.01;
    o.http.connect_timeout_s = 5;
    o.http.low_speed_time_s = 5;
    return o;
  }

  void expect_all_files(const FakeZenodo& z, const FetchResult& r) {
    ASSERT_EQ(r.files.size(), z.files.content.size());
    for (const auto& [key, body] : z.files.content) {
      EXPECT_EQ(slurp(cache_ / key), body) << key;
      EXPECT_FALSE(fs::exists(cache_ / (key + ".part")));
    }
    EXPECT_TRUE(fs::exists(cache_ / ("record-" + kRecord + ".json")));
    const std::string manifest = slurp(cache_ / "MANIFEST.md5");
    for (const auto& [key, body] : z.files.content) EXPECT_NE(manifest.find(md5_hex(body) + "  " + key + "\n"), std::string::npos);
  }

  std::string error_of(const FetchOptions& o) {
    try {
      fetch_record(o);
    } catch (const DataError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected a DataError";
    return "";
  }

  fs::path cache_;
};

TEST_F(DataFetcher, LegacyShapeWithBucketLinks) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return legacy_record(b, z.files); };
  const FetchResult r = fetch_record(options(z));
  expect_all_files(z, r);
  EXPECT_FALSE(r.from_cache);
  EXPECT_EQ(z.count("/api/files/bucket-uuid/kieselkalk%20shear.csv"), 1u);
}

TEST_F(DataFetcher, TransitionalShapeSkipsTheBrokenSelfLink) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return transitional_record(b, z.files); };
  expect_all_files(z, fetch_record(options(z)));
  EXPECT_EQ(z.count("/api/records/" + kRecord + "/files/file-uuid"), 0u);
  EXPECT_EQ(z.count("/api/records/" + kRecord + "/files/calcite_compression.csv/content"), 1u);
}

TEST_F(DataFetcher, CurrentShapeWithContentLinks) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  expect_all_files(z, fetch_record(options(z)));
}

TEST_F(DataFetcher, RecordWithoutFilesFallsBackToTheListing) {
  FakeZenodo z;
  z.record = [&](const std::string&) { return json{{"id", 1423742}}; };
  z.override_reply = [&](const HttpRequest& r, int) -> std::optional<HttpReply> {
    if (r.target != "/api/records/" + kRecord + "/files") return std::nullopt;
    json listing = current_record(z.base(), z.files);
    return HttpReply::text(200, json{{"entries", listing["files"]}}.dump());
  };
  expect_all_files(z, fetch_record(options(z)));
}

TEST_F(DataFetcher, ChecksumMismatchDeletesTheFile) {
  FakeZenodo z;
  z.record = [&](const std::string& b) {
    json rec = current_record(b, z.files);
    rec["files"][0]["checksum"] = "md5:" + md5_hex("something else");
    return rec;
  };
  const std::string e = error_of(options(z));
  EXPECT_NE(e.find("checksum mismatch"), std::string::npos) << e;
  EXPECT_NE(e.find("calcite_compression.csv"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(cache_ / "calcite_compression.csv"));
  EXPECT_FALSE(fs::exists(cache_ / "calcite_compression.csv.part"));
  EXPECT_FALSE(fs::exists(cache_ / ("record-" + kRecord + ".json"))) << "an incomplete cache must not look complete";
}

TEST_F(DataFetcher, TruncatedTransferResumesWithARangeRequest) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  const std::string target = "/api/records/" + kRecord + "/files/calcite_compression.csv/content";
  z.override_reply = [&](const HttpRequest& r, int nth) -> std::optional<HttpReply> {
    if (r.target != target || nth != 1) return std::nullopt;
    return HttpReply{200, {}, z.files.content.at("calcite_compression.csv"), 80000, true};
  };
  expect_all_files(z, fetch_record(options(z)));
  const auto requests = z.server().requests();
  std::vector<std::string> ranges;
  for (const auto& r : requests)
    if (r.target == target) ranges.push_back(r.headers.contains("range") ? r.headers.at("range") : "");
  ASSERT_EQ(ranges.size(), 2u);
  EXPECT_EQ(ranges[0], "");
  EXPECT_EQ(ranges[1], "bytes=80000-");
}

TEST_F(DataFetcher, TruncatedTransferRestartsWhenTheServerIgnoresRanges) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  const std::string target = "/api/records/" + kRecord + "/files/calcite_compression.csv/content";
  z.override_reply = [&](const HttpRequest& r, int nth) -> std::optional<HttpReply> {
    if (r.target != target) return std::nullopt;
    HttpReply whole{200, {}, z.files.content.at("calcite_compression.csv"), std::nullopt, false};
    if (nth == 1) whole.cut_after = 80000;
    return whole;
  };
  expect_all_files(z, fetch_record(options(z)));
}

TEST_F(DataFetcher, PartialFileFromAnEarlierRunIsResumed) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  fs::create_directories(cache_);
  const std::string body = z.files.content.at("calcite_compression.csv");
  std::ofstream(cache_ / "calcite_compression.csv.part", std::ios::binary) << body.substr(0, 12345);
  expect_all_files(z, fetch_record(options(z)));
  for (const auto& r : z.server().requests()) {
    if (r.target.find("calcite_compression.csv") != std::string::npos) {
      EXPECT_EQ(r.headers.at("range"), "bytes=12345-");
    }
  }
}

TEST_F(DataFetcher, ServerErrorThenSuccessIsRetried) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  z.override_reply = [&](const HttpRequest&, int nth) -> std::optional<HttpReply> {
    if (nth == 1) return HttpReply::text(500, "busy");  // the record and every file fail once
    return std::nullopt;
  };
  expect_all_files(z, fetch_record(options(z)));
  EXPECT_EQ(z.count("/api/records/" + kRecord), 2u);
}

TEST_F(DataFetcher, RateLimitIsRetriedAfterTheAnnouncedDelay) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  z.override_reply = [&](const HttpRequest& r, int nth) -> std::optional<HttpReply> {
    if (r.target == "/api/records/" + kRecord && nth == 1) return HttpReply{429, {{"Retry-After", "1"}}, "", std::nullopt, false};
    return std::nullopt;
  };
  expect_all_files(z, fetch_record(options(z)));
}

TEST_F(DataFetcher, PersistentServerErrorGivesUpWithTheStatus) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  z.override_reply = [&](const HttpRequest&, int) -> std::optional<HttpReply> { return HttpReply::text(503, "down"); };
  const std::string e = error_of(options(z));
  EXPECT_NE(e.find("HTTP 503"), std::string::npos) << e;
  EXPECT_EQ(z.count("/api/records/" + kRecord), 3u) << "max_attempts";
}

TEST_F(DataFetcher, MissingRecordIsAnHttpError) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  FetchOptions o = options(z);
  o.location.record_id = "999";
  const std::string e = error_of(o);
  EXPECT_NE(e.find("/api/records/999: HTTP 404"), std::string::npos) << e;
  EXPECT_EQ(z.server().request_count(), 1u) << "404 is not retried";
}

TEST_F(DataFetcher, FileMissingAtEveryUrlIsAnError) {
  FakeZenodo z;
  z.record = [&](const std::string& b) {
    json rec = current_record(b, z.files);
    rec["files"].push_back({{"key", "gone.csv"}, {"size", 3}, {"checksum", "md5:" + md5_hex("abc")}});
    return rec;
  };
  const std::string e = error_of(options(z));
  EXPECT_NE(e.find("gone.csv: no download URL worked"), std::string::npos) << e;
  EXPECT_EQ(z.count("/records/" + kRecord + "/files/gone.csv?download=1"), 1u) << "the last candidate was tried";
}

TEST_F(DataFetcher, RedirectIsFollowed) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  z.override_reply = [&](const HttpRequest& r, int) -> std::optional<HttpReply> {
    for (const auto& [key, body] : z.files.content) {
      if (r.target == "/api/records/" + kRecord + "/files/" + url_encode_segment(key) + "/content")
        return HttpReply::redirect(z.base() + "/storage/" + url_encode_segment(key));
      if (r.target == "/storage/" + url_encode_segment(key)) return HttpReply{200, {}, body, std::nullopt, true};
    }
    return std::nullopt;
  };
  expect_all_files(z, fetch_record(options(z)));
  EXPECT_EQ(z.count("/storage/calcite_compression.csv"), 1u);
}

TEST_F(DataFetcher, CompleteCacheSendsNoRequest) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  expect_all_files(z, fetch_record(options(z)));
  const std::size_t before = z.server().request_count();
  const FetchResult again = fetch_record(options(z));
  EXPECT_TRUE(again.from_cache);
  EXPECT_EQ(z.server().request_count(), before);
  FetchOptions offline = options(z);
  offline.offline = true;
  EXPECT_TRUE(fetch_record(offline).from_cache);
  EXPECT_EQ(z.server().request_count(), before);
}

TEST_F(DataFetcher, CorruptedCacheIsFetchedAgain) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  fetch_record(options(z));
  std::ofstream(cache_ / "kieselkalk shear.csv", std::ios::binary) << "tampered";
  FetchOptions offline = options(z);
  offline.offline = true;
  EXPECT_NE(error_of(offline).find("offline"), std::string::npos);
  const FetchResult r = fetch_record(options(z));
  EXPECT_FALSE(r.from_cache);
  expect_all_files(z, r);
}

TEST_F(DataFetcher, NobodyListeningIsAConnectError) {
  FetchOptions o;
  o.location = {"http://127.0.0.1:" + std::to_string(unused_loopback_port()), kRecord};
  o.cache_dir = cache_;
  o.backoff_initial_s = 0.001;
  const std::string e = error_of(o);
  EXPECT_NE(e.find("cannot connect"), std::string::npos) << e;
}

TEST_F(DataFetcher, FullDiskIsAWriteError) {
  FakeZenodo z;
  z.record = [&](const std::string& b) { return current_record(b, z.files); };
  fs::create_directories(cache_);
  // Writing through this link fails with ENOSPC, as on a full disk.
  fs::create_symlink("/dev/full", cache_ / "calcite_compression.csv.part");
  const std::string e = error_of(options(z));
  EXPECT_NE(e.find("disk full"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(cache_ / "calcite_compression.csv"));
}

TEST_F(DataFetcher, UnsafeFileNameIsRejected) {
  FakeZenodo z;
  z.record = [&](const std::string& b) {
    json rec = current_record(b, z.files);
    rec["files"][0]["key"] = "../escape.csv";
    return rec;
  };
  EXPECT_NE(error_of(options(z)).find("unsafe file name"), std::string::npos);
}

}  // namespace
}  // namespace ballast::data::testing
