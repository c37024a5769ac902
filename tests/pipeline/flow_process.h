#pragma once
// Drives the real `flow` program in a private temporary directory, as a user would.
#include <sys/types.h>

#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace flow::testing {

struct FlowRun {
  int rc = -1;
  std::string out, err;
};

class Sandbox {
 public:
  Sandbox();
  ~Sandbox();
  Sandbox(const Sandbox&) = delete;
  Sandbox& operator=(const Sandbox&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  void write(const std::string& rel, const std::string& content, bool executable = false) const;
  std::string read(const std::string& rel) const;
  bool exists(const std::string& rel) const;

  FlowRun flow(const std::string& args) const;
  // Starts flow in the background; stdout/stderr go to files named after `tag`.
  pid_t spawn(const std::string& args, const std::string& tag) const;
  // Waits until `rel` exists (true) or `seconds` pass (false).
  bool wait_for(const std::string& rel, double seconds) const;

  nlohmann::json provenance() const;
  // Keys of the jobs whose latest record was made by the latest run.
  std::set<std::string> ran_in_last_run() const;

 private:
  std::filesystem::path dir_;
};

}  // namespace flow::testing
