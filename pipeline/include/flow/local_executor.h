#pragma once
// Runs jobs on this machine. Each job gets a small supervisor process (a fork of the runner) that
// owns the job's process group: it kills the whole group when asked, when the command ends (no
// stray background writers), or when the runner dies, even by kill -9 (PR_SET_PDEATHSIG).
#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <map>

#include "flow/executor.h"

namespace flow {

class LocalExecutor final : public Executor {
 public:
  LocalExecutor();
  ~LocalExecutor() override;
  LocalExecutor(const LocalExecutor&) = delete;
  LocalExecutor& operator=(const LocalExecutor&) = delete;

  void start(const ExecJob& job) override;
  std::vector<ExecResult> wait(std::chrono::milliseconds timeout) override;
  bool interrupted() const override { return interrupted_; }
  void cancel_all() override;
  std::size_t running() const override { return running_.size(); }

 private:
  struct Running {
    std::size_t id;
    int report_fd;
    std::chrono::steady_clock::time_point start;
  };
  void reap(std::vector<ExecResult>& done);
  sigset_t mask_{}, old_mask_{};
  std::map<pid_t, Running> running_;
  bool interrupted_ = false;
};

}  // namespace flow
