#include "flow/slurm_executor.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "flow/error.h"
#include "flow/provenance.h"
#include "flow/slurm_submit.h"

namespace flow {

namespace fs = std::filesystem;

namespace {

constexpr int kSubmitAttempts = 3;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_atomically(const std::string& path, const std::string& text) {
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw Error(tmp + ": cannot write");
  }
  fs::rename(tmp, path);
}

void append_to_log(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::app) << text;
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

}  // namespace

SlurmExecutor::SlurmExecutor(SlurmOptions options, SlurmClient& client, const std::string& state_dir, Notify notify)
    : opt_(std::move(options)), client_(client), notify_(std::move(notify)) {
  workdir_ = fs::current_path().string();
  submit_root_ = (fs::absolute(state_dir) / "slurm").lexically_normal().string();
  fs::create_directories(submit_root_);
  cancel_leftovers();
  sigemptyset(&mask_);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&mask_, s);
  ::sigprocmask(SIG_BLOCK, &mask_, &old_mask_);
}

SlurmExecutor::~SlurmExecutor() {
  // Only reached with jobs in flight when the runner gave up by an exception: leave nothing queued.
  if (auto ids = base_ids(false); !ids.empty()) client_.cancel(ids);
  ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
}

std::vector<std::string> SlurmExecutor::base_ids(bool only_uncancelled) const {
  std::set<std::string> ids;
  for (const auto& [id, a] : active_)
    if (!only_uncancelled || !a.cancelled_at) ids.insert(a.base_id);
  return {ids.begin(), ids.end()};
}

void SlurmExecutor::cancel_leftovers() {
  // The run lock admits one runner per directory, so every submission directory still here was
  // left by a runner that died (kill -9, power loss) with its jobs possibly still queued.
  std::vector<std::string> ids;
  for (const auto& entry : fs::directory_iterator(submit_root_)) {
    std::string id = read_text((entry.path() / "job_id").string());
    if (!id.empty()) ids.push_back(id);
    fs::remove_all(entry.path());
  }
  if (ids.empty()) return;
  client_.cancel(ids);  // jobs that already ended make scancel complain; nothing to do about them
  if (notify_) notify_("flow: cancelled SLURM job(s) " + joined(ids) + ", left behind by an earlier flow that was killed");
}

void SlurmExecutor::start(const ExecJob& job) {
  queued_.push_back({job, sbatch_resource_options(job, opt_.for_rule(rule_of_key(job.name)))});
}

std::string SlurmExecutor::status_path(const Active& a) const { return a.dir + "/" + std::to_string(a.task) + ".status"; }
std::string SlurmExecutor::output_path(const Active& a) const { return a.dir + "/" + std::to_string(a.task) + ".out"; }

void SlurmExecutor::submit_queued() {
  if (queued_.empty()) return;
  // Groups keep the runner's order (critical path first) by their first member.
  std::vector<std::vector<Queued>> groups;
  std::map<std::pair<std::string, std::vector<std::string>>, std::size_t> index;
  for (auto& q : queued_) {
    auto key = std::make_pair(rule_of_key(q.job.name), q.options);
    auto [it, fresh] = index.try_emplace(key, groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(std::move(q));
  }
  queued_.clear();
  for (auto& g : groups) {
    if (g.size() >= opt_.array_min) {
      for (std::size_t b = 0; b < g.size(); b += opt_.array_max) submit(g, b, std::min(g.size(), b + opt_.array_max), true);
    } else {
      for (std::size_t i = 0; i < g.size(); ++i) submit(g, i, i + 1, false);
    }
  }
}

void SlurmExecutor::submit(std::vector<Queued>& group, std::size_t begin, std::size_t end, bool as_array) {
  if (interrupted_) {  // Ctrl-C while an earlier sbatch was retried
    for (std::size_t i = begin; i < end; ++i) not_submitted(group[i].job);
    return;
  }
  std::size_t n = end - begin;
  std::string dir = submit_root_ + "/" + std::to_string(static_cast<long long>(unix_now())) + "-" +
                    std::to_string(::getpid()) + "-" + std::to_string(submissions_++);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<BatchTask> tasks;
  for (std::size_t i = 0; i < n; ++i) tasks.push_back({&group[begin + i].job, dir + "/" + std::to_string(i) + ".status"});
  std::string script = dir + "/job.sh";
  write_atomically(script, batch_script(tasks));
  const ExecJob& first = group[begin].job;
  std::string name = as_array ? rule_of_key(first.name) + "[" + std::to_string(n) + " jobs]" : first.name;
  std::vector<std::string> options = {"--job-name=" + name, "--chdir=" + workdir_,
                                      "--output=" + dir + (as_array ? "/%a.out" : "/0.out")};
  if (as_array) options.push_back("--array=0-" + std::to_string(n - 1));
  options.insert(options.end(), group[begin].options.begin(), group[begin].options.end());

  SubmitResult r;
  for (int attempt = 1; attempt <= kSubmitAttempts; ++attempt) {
    r = client_.submit(options, script);
    if (!r.job_id.empty() || attempt == kSubmitAttempts) break;
    auto wait = std::chrono::duration<double>(opt_.submit_retry_s * (1 << (attempt - 1)));
    if (!pause(Clock::now() + std::chrono::duration_cast<Clock::duration>(wait))) break;
  }
  if (r.job_id.empty()) {
    std::string note = "flow: sbatch did not accept the job: " + r.error + "\n  sbatch " + joined(options) + " " + script + "\n";
    for (std::size_t i = begin; i < end; ++i) {
      std::ofstream(group[i].job.log_path, std::ios::binary | std::ios::trunc) << note;
      finish(group[i].job, 255, 0, "");
    }
    fs::remove_all(dir);
    return;
  }
  write_atomically(dir + "/job_id", r.job_id);
  if (as_array && notify_)
    notify_("flow: submitted " + std::to_string(n) + " jobs of rule " + rule_of_key(first.name) + " as SLURM array job " +
            r.job_id + " (task list: " + script + ")");
  std::string requests;
  for (const auto& o : group[begin].options)
    if (o.rfind("--time=", 0) == 0 || o.rfind("--mem=", 0) == 0) requests += (requests.empty() ? "" : " ") + o;
  tasks_left_[dir] = n;
  for (std::size_t i = 0; i < n; ++i) {
    Active a;
    a.job = std::move(group[begin + i].job);
    a.base_id = r.job_id;
    a.slurm_id = as_array ? r.job_id + "_" + std::to_string(i) : r.job_id;
    a.requests = requests;
    a.dir = dir;
    a.task = i;
    std::size_t id = a.job.id;
    active_.emplace(id, std::move(a));
  }
}

void SlurmExecutor::poll() {
  auto listed = client_.queue(base_ids(false));
  if (!listed) {
    if (failed_polls_++ % 10 == 0 && notify_)
      notify_("flow: warning: squeue failed; the jobs' status files are still read, and SLURM is asked again "
              "at the next poll");
  } else {
    failed_polls_ = 0;
  }
  std::map<std::string, SlurmJobState> by_id;
  if (listed)
    for (auto& s : *listed) by_id[s.id] = s;
  if (listed) {
    std::set<std::string> unlisted;
    for (const auto& [id, a] : active_)
      if (!by_id.count(a.slurm_id)) unlisted.insert(a.base_id);
    if (!unlisted.empty())
      if (auto acct = client_.accounting({unlisted.begin(), unlisted.end()}))
        for (auto& s : *acct) by_id.emplace(s.id, s);
  }
  for (auto it = active_.begin(); it != active_.end();) {
    auto next = std::next(it);
    std::optional<TaskStatus> status;
    if (fs::exists(status_path(it->second))) status = parse_task_status(read_text(status_path(it->second)));
    std::optional<SlurmJobState> slurm;
    if (auto s = by_id.find(it->second.slurm_id); s != by_id.end()) slurm = s->second;
    if (listed || status) settle(it, slurm, status);
    it = next;
  }
}

void SlurmExecutor::settle(std::map<std::size_t, Active>::iterator it, const std::optional<SlurmJobState>& slurm,
                           const std::optional<TaskStatus>& status) {
  Active& a = it->second;
  auto now = Clock::now();
  bool success = status && status->exit_status == 0;
  if (!success && slurm && !is_terminal(slurm->state)) {  // queued or running
    a.unresolved_since.reset();
    if (!a.cancelled_at || now - *a.cancelled_at < std::chrono::duration<double>(opt_.cancel_wait_s)) return;
    finish(a.job, 130, 0,
           "flow: cancelled SLURM job " + a.slurm_id + " (scancel), but SLURM did not confirm that it ended; check squeue\n");
    forget(it);
    return;
  }
  std::string slurm_output = read_text(output_path(a));
  Outcome o = classify({slurm, status, slurm_output, a.slurm_id, a.requests, a.cancelled_at.has_value()});
  // Ended without a status file, or no longer listed: the file may still be on its way (NFS
  // attribute caches), unless SLURM's verdict does not depend on it.
  bool verdict_needs_status = !slurm || slurm->state == "COMPLETED" || (slurm->state == "FAILED" && o.exit_status != 137);
  if (!status && verdict_needs_status) {
    if (!a.unresolved_since) a.unresolved_since = now;
    if (now - *a.unresolved_since < std::chrono::duration<double>(opt_.status_wait_s)) return;
  }
  double wall = status ? status->elapsed_s : slurm && slurm->elapsed_s >= 0 ? slurm->elapsed_s : 0;
  std::string note;
  if (!o.summary.empty()) note += "flow: " + o.summary + "\n";
  if (!slurm_output.empty()) note += "flow: SLURM's output for job " + a.slurm_id + ":\n" + slurm_output;
  finish(a.job, o.exit_status, wall, note);
  forget(it);
}

void SlurmExecutor::forget(std::map<std::size_t, Active>::iterator it) {
  const Active& a = it->second;
  std::error_code ec;
  fs::remove(status_path(a), ec);
  fs::remove(output_path(a), ec);
  if (--tasks_left_[a.dir] == 0) {
    fs::remove_all(a.dir, ec);
    tasks_left_.erase(a.dir);
  }
  active_.erase(it);
}

void SlurmExecutor::not_submitted(const ExecJob& job) {
  std::ofstream(job.log_path, std::ios::binary | std::ios::trunc) << "flow: not submitted to SLURM: flow was interrupted\n";
  finish(job, 130, 0, "");
}

void SlurmExecutor::finish(const ExecJob& job, int exit_status, double wall_s, const std::string& note) {
  if (!note.empty()) append_to_log(job.log_path, note);
  ExecResult r;
  r.id = job.id;
  r.exit_status = exit_status;
  r.wall_s = wall_s;
  done_.push_back(r);
}

bool SlurmExecutor::pause(Clock::time_point until) {
  auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
  if (left <= 0) return true;
  timespec ts{static_cast<time_t>(left / 1000), static_cast<long>(left % 1000) * 1000000L};
  siginfo_t info;
  int sig = ::sigtimedwait(&mask_, &info, &ts);
  if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) {
    interrupted_ = true;
    return false;
  }
  return true;
}

std::vector<ExecResult> SlurmExecutor::wait(std::chrono::milliseconds timeout) {
  auto deadline = Clock::now() + timeout;
  for (;;) {
    submit_queued();
    if (!active_.empty() && Clock::now() >= next_poll_) {
      poll();
      next_poll_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt_.poll_s));
    }
    if (!done_.empty() || Clock::now() >= deadline) break;
    if (!pause(active_.empty() ? deadline : std::min(deadline, next_poll_))) break;
  }
  return std::exchange(done_, {});
}

void SlurmExecutor::cancel_all() {
  for (auto& q : queued_) not_submitted(q.job);
  queued_.clear();
  std::vector<std::string> ids = base_ids(true);
  if (ids.empty()) return;
  auto now = Clock::now();
  for (auto& [id, a] : active_)
    if (!a.cancelled_at) a.cancelled_at = now;
  std::string error = client_.cancel(ids);
  if (!error.empty() && notify_) notify_("flow: warning: " + error + "; cancel the jobs yourself: scancel " + joined(ids));
  next_poll_ = now;
}

}  // namespace flow
