#pragma once
// A tiny HTTP/1.1 server on 127.0.0.1 for the fetcher tests: each request goes to a handler that
// the test writes, which can answer with any status, redirect, cut a body short, or honour ranges.
#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace ballast::data::testing {

struct HttpRequest {
  std::string method, target;                 // target: path and query
  std::map<std::string, std::string> headers;  // names lower-case
};

struct HttpReply {
  int status = 200;
  std::vector<std::pair<std::string, std::string>> headers;
  std::string body;
  std::optional<std::size_t> cut_after;  // close after this many body bytes (Content-Length stays full)
  bool ranges = false;                   // answer "Range: bytes=N-" with 206 and the tail

  static HttpReply text(int status, std::string body) { return {status, {}, std::move(body), std::nullopt, false}; }
  static HttpReply redirect(const std::string& location) { return {302, {{"Location", location}}, "", std::nullopt, false}; }
};

class LoopbackServer {
 public:
  using Handler = std::function<HttpReply(const HttpRequest&)>;
  explicit LoopbackServer(Handler handler);
  ~LoopbackServer();
  LoopbackServer(const LoopbackServer&) = delete;
  LoopbackServer& operator=(const LoopbackServer&) = delete;

  std::string base_url() const;  // "http://127.0.0.1:<port>"
  std::vector<HttpRequest> requests() const;
  std::size_t request_count() const;

 private:
  void serve();
  void answer(int client);

  Handler handler_;
  int listener_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::vector<HttpRequest> requests_;
  std::thread thread_;
};

// A port on 127.0.0.1 where nobody listens (bound, then released).
int unused_loopback_port();

}  // namespace ballast::data::testing
