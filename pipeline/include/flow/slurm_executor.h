#pragma once
// Runs jobs on a SLURM cluster that shares the working directory with this machine. start()
// only queues a job; the next wait() submits everything queued, like jobs of one rule with equal
// requests as one job array when there are at least array_min of them. wait() asks squeue about
// all submitted jobs at most once per poll_s (sacct for jobs squeue has forgotten), and reads
// each job's status file; a job is done when its status file says so or SLURM says it ended. What
// SLURM reports (time limit, memory, node failure, cancellation) is appended to the job's log, so
// the runner's failure report shows it. Nothing compares clocks across hosts. Jobs left queued by
// a runner that was killed are cancelled when the next one starts.
#include <signal.h>

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flow/executor.h"
#include "flow/slurm_client.h"
#include "flow/slurm_options.h"

namespace flow {

class SlurmExecutor final : public Executor {
 public:
  using Notify = std::function<void(const std::string&)>;
  // state_dir: where batch scripts, SLURM's own output and status files go (must be shared with
  // the nodes); jobs run in the current directory.
  SlurmExecutor(SlurmOptions options, SlurmClient& client, const std::string& state_dir, Notify notify = {});
  ~SlurmExecutor() override;
  SlurmExecutor(const SlurmExecutor&) = delete;
  SlurmExecutor& operator=(const SlurmExecutor&) = delete;

  void start(const ExecJob& job) override;
  std::vector<ExecResult> wait(std::chrono::milliseconds timeout) override;
  bool interrupted() const override { return interrupted_; }
  void cancel_all() override;
  std::size_t running() const override { return queued_.size() + active_.size() + done_.size(); }

 private:
  using Clock = std::chrono::steady_clock;
  struct Queued {
    ExecJob job;
    std::vector<std::string> options;  // what decides whether jobs may share an array
  };
  struct Active {
    ExecJob job;
    std::string slurm_id, base_id, requests;
    std::string dir;  // the submission's directory
    std::size_t task = 0;
    std::optional<Clock::time_point> unresolved_since;  // ended without a status file, or not listed
    std::optional<Clock::time_point> cancelled_at;
  };

  std::vector<std::string> base_ids(bool only_uncancelled) const;  // job ids, an array's once
  void cancel_leftovers();
  void submit_queued();
  void submit(std::vector<Queued>& group, std::size_t begin, std::size_t end, bool as_array);
  void poll();
  void settle(std::map<std::size_t, Active>::iterator it, const std::optional<SlurmJobState>& slurm,
              const std::optional<TaskStatus>& status);
  void forget(std::map<std::size_t, Active>::iterator it);  // its files, and its submission's when it was the last
  void finish(const ExecJob& job, int exit_status, double wall_s, const std::string& note);
  void not_submitted(const ExecJob& job);
  bool pause(Clock::time_point until);  // sleeps; false when a stop signal arrived
  std::string status_path(const Active& a) const;
  std::string output_path(const Active& a) const;

  SlurmOptions opt_;
  SlurmClient& client_;
  std::string submit_root_, workdir_;
  Notify notify_;
  std::vector<Queued> queued_;
  std::map<std::size_t, Active> active_;
  std::map<std::string, std::size_t> tasks_left_;  // per submission directory
  std::vector<ExecResult> done_;
  Clock::time_point next_poll_{};
  std::size_t submissions_ = 0, failed_polls_ = 0;
  sigset_t mask_{}, old_mask_{};
  bool interrupted_ = false;
};

}  // namespace flow
