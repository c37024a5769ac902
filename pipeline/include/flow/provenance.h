#pragma once
// Facts about one run of the runner that every job record carries (host, git commit), and the
// per-output provenance record itself.
#include <string>

#include <nlohmann/json.hpp>

namespace flow {

struct RunInfo {
  std::string host;
  std::string git_commit;  // "unknown" outside a git work tree
  bool git_dirty = false;
  std::string flow_version;
};

RunInfo collect_run_info();
std::string iso_time(double unix_seconds);
double unix_now();

}  // namespace flow
