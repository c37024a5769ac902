#include "ballast/data/http.h"

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <mutex>

#include "ballast/data/error.h"

namespace ballast::data {

namespace {

void global_init() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (curl_global_init(CURL_GLOBAL_DEFAULT) != CURLE_OK) throw DataError("libcurl: global initialisation failed");
  });
}

TransferFailure classify(CURLcode code) {
  switch (code) {
    case CURLE_OK: return TransferFailure::none;
    case CURLE_COULDNT_RESOLVE_HOST:
    case CURLE_COULDNT_RESOLVE_PROXY: return TransferFailure::resolve;
    case CURLE_COULDNT_CONNECT: return TransferFailure::connect;
    case CURLE_OPERATION_TIMEDOUT: return TransferFailure::timeout;
    case CURLE_PARTIAL_FILE:
    case CURLE_RECV_ERROR:
    case CURLE_GOT_NOTHING: return TransferFailure::truncated;
    case CURLE_WRITE_ERROR: return TransferFailure::write;
    default: return TransferFailure::other;
  }
}

// What one transfer's callbacks share.
struct Transfer {
  BodySink* sink = nullptr;
  const ProgressFn* progress = nullptr;
  HttpResult result;
  long header_status = 0;  // status line of the response whose headers are arriving
  bool begun = false;
};

std::size_t on_header(char* data, std::size_t size, std::size_t count, void* user) {
  auto& t = *static_cast<Transfer*>(user);
  std::string line(data, size * count);
  if (line.rfind("HTTP/", 0) == 0) {
    // A new response (after a redirect or a 100-continue) starts: forget the previous one's headers.
    const auto space = line.find(' ');
    t.header_status = space == std::string::npos ? 0 : std::atol(line.c_str() + space + 1);
    t.result.retry_after_s.reset();
    t.result.content_length.reset();
    return size * count;
  }
  const auto colon = line.find(':');
  if (colon == std::string::npos) return size * count;
  std::string name = line.substr(0, colon);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::string value = line.substr(colon + 1);
  if (name == "retry-after") {
    const long seconds = std::atol(value.c_str());
    if (seconds > 0) t.result.retry_after_s = seconds;
  } else if (name == "content-length") {
    t.result.content_length = std::strtoull(value.c_str(), nullptr, 10);
  }
  return size * count;
}

std::size_t on_body(char* data, std::size_t size, std::size_t count, void* user) {
  auto& t = *static_cast<Transfer*>(user);
  const std::size_t n = size * count;
  if (t.header_status < 200 || t.header_status >= 300) {
    // Error pages must never reach the data file.
    if (t.result.error_body.size() < 2000) t.result.error_body.append(data, std::min<std::size_t>(n, 2000));
    return n;
  }
  if (!t.begun) {
    t.begun = true;
    if (!t.sink->begin(t.header_status)) return 0;
  }
  if (!t.sink->write(data, n)) return 0;  // makes curl stop with CURLE_WRITE_ERROR
  t.result.body_bytes += n;
  return n;
}

int on_progress(void* user, curl_off_t total, curl_off_t done, curl_off_t, curl_off_t) {
  auto& t = *static_cast<Transfer*>(user);
  if (t.progress && *t.progress) (*t.progress)(std::uint64_t(done), std::uint64_t(total));
  return 0;
}

class StringSink : public BodySink {
 public:
  explicit StringSink(std::string& out) : out_(out) {}
  bool begin(long) override {
    out_.clear();
    return true;
  }
  bool write(const char* bytes, std::size_t size) override {
    out_.append(bytes, size);
    return true;
  }

 private:
  std::string& out_;
};

}  // namespace

struct HttpClient::Impl {
  HttpOptions options;
  CURL* curl = nullptr;
};

HttpClient::HttpClient(HttpOptions options) : impl_(std::make_unique<Impl>()) {
  global_init();
  impl_->options = std::move(options);
  impl_->curl = curl_easy_init();
  if (!impl_->curl) throw DataError("libcurl: cannot create a transfer handle");
}

HttpClient::~HttpClient() { curl_easy_cleanup(impl_->curl); }

HttpResult HttpClient::get(const std::string& url, BodySink& sink, std::uint64_t resume_from,
                           const ProgressFn& progress) {
  CURL* c = impl_->curl;
  const HttpOptions& o = impl_->options;
  curl_easy_reset(c);
  Transfer t;
  t.sink = &sink;
  t.progress = &progress;
  char error[CURL_ERROR_SIZE] = {0};
  curl_easy_setopt(c, CURLOPT_URL, url.c_str());
  curl_easy_setopt(c, CURLOPT_FOLLOWLOCATION, 1L);
  curl_easy_setopt(c, CURLOPT_MAXREDIRS, o.max_redirects);
  curl_easy_setopt(c, CURLOPT_CONNECTTIMEOUT, o.connect_timeout_s);
  curl_easy_setopt(c, CURLOPT_LOW_SPEED_LIMIT, 1L);
  curl_easy_setopt(c, CURLOPT_LOW_SPEED_TIME, o.low_speed_time_s);
  curl_easy_setopt(c, CURLOPT_USERAGENT, o.user_agent.c_str());
  curl_easy_setopt(c, CURLOPT_ERRORBUFFER, error);
  curl_easy_setopt(c, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(c, CURLOPT_HEADERFUNCTION, on_header);
  curl_easy_setopt(c, CURLOPT_HEADERDATA, &t);
  curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, on_body);
  curl_easy_setopt(c, CURLOPT_WRITEDATA, &t);
  curl_easy_setopt(c, CURLOPT_NOPROGRESS, 0L);
  curl_easy_setopt(c, CURLOPT_XFERINFOFUNCTION, on_progress);
  curl_easy_setopt(c, CURLOPT_XFERINFODATA, &t);
  if (resume_from > 0) curl_easy_setopt(c, CURLOPT_RESUME_FROM_LARGE, curl_off_t(resume_from));
  const CURLcode code = curl_easy_perform(c);
  curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &t.result.status);
  char* effective = nullptr;
  if (curl_easy_getinfo(c, CURLINFO_EFFECTIVE_URL, &effective) == CURLE_OK && effective)
    t.result.effective_url = effective;
  // curl refuses a 200 answer to a range request before any body arrives; the caller restarts.
  if (code == CURLE_RANGE_ERROR) {
    t.result.range_ignored = true;
    return t.result;
  }
  t.result.failure = classify(code);
  if (t.result.failure != TransferFailure::none)
    t.result.failure_text = error[0] ? error : curl_easy_strerror(code);
  return t.result;
}

HttpResult HttpClient::get_text(const std::string& url, std::string& body) {
  StringSink sink(body);
  body.clear();
  return get(url, sink);
}

std::string describe(const HttpResult& r) {
  switch (r.failure) {
    case TransferFailure::none: return "HTTP " + std::to_string(r.status);
    case TransferFailure::resolve: return "cannot resolve the host (no network or DNS?): " + r.failure_text;
    case TransferFailure::connect: return "cannot connect (no network, or the server is down): " + r.failure_text;
    case TransferFailure::timeout: return "timed out: " + r.failure_text;
    case TransferFailure::truncated: return "transfer cut off: " + r.failure_text;
    case TransferFailure::write: return "cannot store the data: " + r.failure_text;
    case TransferFailure::other: return r.failure_text;
  }
  return r.failure_text;
}

std::string url_encode_segment(const std::string& s) {
  std::string out;
  char hex[4];
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += char(c);
    } else {
      std::snprintf(hex, sizeof hex, "%%%02X", unsigned(c));
      out += hex;
    }
  }
  return out;
}

}  // namespace ballast::data
