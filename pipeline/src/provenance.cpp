#include "flow/provenance.h"

#include <chrono>
#include <cstdio>
#include <ctime>

#include "flow/lock.h"

#ifndef FLOW_VERSION
#define FLOW_VERSION "unknown"
#endif

namespace flow {

namespace {

std::string command_output(const char* command) {
  std::string out;
  if (std::FILE* p = ::popen(command, "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    if (::pclose(p) != 0) return {};
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

}  // namespace

RunInfo collect_run_info() {
  RunInfo info;
  info.host = host_name();
  info.git_commit = command_output("git rev-parse HEAD 2>/dev/null");
  if (info.git_commit.empty()) info.git_commit = "unknown";
  else info.git_dirty = !command_output("git status --porcelain --untracked-files=no 2>/dev/null").empty();
  info.flow_version = FLOW_VERSION;
  return info;
}

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string iso_time(double unix_seconds) {
  std::time_t t = static_cast<std::time_t>(unix_seconds);
  char buf[64];
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  int ms = static_cast<int>((unix_seconds - static_cast<double>(t)) * 1000);
  std::size_t n = std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  std::snprintf(buf + n, sizeof buf - n, ".%03dZ", ms);
  return buf;
}

}  // namespace flow
