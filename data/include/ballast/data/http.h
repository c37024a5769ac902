#pragma once
// A small blocking HTTP client over libcurl: the one place that knows curl, so the fetcher's retry,
// resume and checksum logic reads as plain code.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace ballast::data {

struct HttpOptions {
  long connect_timeout_s = 20;
  long low_speed_time_s = 60;   // abort when below 1 byte/s for this long (a stalled server)
  long max_redirects = 8;
  std::string user_agent = "ballast-zenodo-fetch";
};

// Receives the body of a 2xx response. begin() is called once before the first bytes with the status
// (206 for a honoured range request). begin() and write() return false when the bytes cannot be
// stored; they run inside libcurl's callbacks and must not throw.
class BodySink {
 public:
  virtual ~BodySink() = default;
  virtual bool begin(long status) = 0;
  virtual bool write(const char* bytes, std::size_t size) = 0;
};

// (bytes so far, total or 0 when unknown); called often, throttled by the receiver.
using ProgressFn = std::function<void(std::uint64_t done, std::uint64_t total)>;

enum class TransferFailure {
  none,
  resolve,    // DNS: no network, or the host does not exist
  connect,    // nobody listens, or the network is unreachable
  timeout,
  truncated,  // the connection closed before the announced length
  write,      // the sink refused bytes (disk full)
  other,
};

struct HttpResult {
  long status = 0;                      // 0 when no response arrived
  TransferFailure failure = TransferFailure::none;
  std::string failure_text;             // curl's message for failure != none
  std::string error_body;               // the body of a non-2xx response (kept short)
  std::string effective_url;            // after redirects
  std::optional<long> retry_after_s;    // from a Retry-After header
  std::uint64_t body_bytes = 0;         // bytes handed to the sink
  std::optional<std::uint64_t> content_length;
  bool range_ignored = false;           // resume asked for, but the server sent the whole file
};

class HttpClient {
 public:
  explicit HttpClient(HttpOptions options = {});
  ~HttpClient();
  HttpClient(const HttpClient&) = delete;
  HttpClient& operator=(const HttpClient&) = delete;

  // GET url; a 2xx body goes to sink. resume_from > 0 asks for the bytes from that offset on.
  HttpResult get(const std::string& url, BodySink& sink, std::uint64_t resume_from = 0,
                 const ProgressFn& progress = {});
  // GET url into a string (small JSON documents). The body is in `body` for 2xx responses.
  HttpResult get_text(const std::string& url, std::string& body);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::string describe(const HttpResult& r);  // "HTTP 404" or "cannot connect: ..."
std::string url_encode_segment(const std::string& s);

}  // namespace ballast::data
