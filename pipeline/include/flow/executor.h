#pragma once
// Where commands run. The runner hands over fully expanded commands and gets exit statuses back;
// an executor never sees the workflow, so a cluster executor can submit the same ExecJob.
#include <chrono>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace flow {

struct ExecJob {
  std::size_t id = 0;
  std::string name;      // the job key, for queue listings
  std::string command;   // run by bash -euo pipefail -c
  std::string log_path;  // receives stdout and stderr
  int threads = 1;
  std::vector<std::pair<std::string, long long>> resources;
};

struct ExecResult {
  std::size_t id = 0;
  int exit_status = 0;  // exit code, or 128 + signal
  double wall_s = 0;
  long peak_rss_kb = 0;
};

class Executor {
 public:
  virtual ~Executor() = default;
  virtual void start(const ExecJob& job) = 0;
  // Returns the jobs that finished within `timeout` (possibly none).
  virtual std::vector<ExecResult> wait(std::chrono::milliseconds timeout) = 0;
  // True once Ctrl-C, SIGTERM or SIGHUP reached the runner.
  virtual bool interrupted() const = 0;
  // Asks every running job to stop; they still finish through wait().
  virtual void cancel_all() = 0;
  virtual std::size_t running() const = 0;
};

}  // namespace flow
