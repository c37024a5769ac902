#include "flow/build.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "flow/job.h"
#include "flow/lock.h"
#include "flow/provenance.h"
#include "flow/signature.h"

namespace flow {

using nlohmann::json;

std::string temporary_output_path(const std::string& path) {
  auto slash = path.rfind('/');
  std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + ".flowtmp." + name;
}

namespace {

std::string log_tail(Disk& disk, const std::string& path, int lines) {
  auto text = disk.read_file(path);
  if (!text || text->empty()) return "    (the log is empty)";
  std::size_t pos = text->size();
  if ((*text)[pos - 1] == '\n') --pos;
  for (int n = 0; n < lines && pos > 0; ++n) {
    pos = text->rfind('\n', pos - 1);
    if (pos == std::string::npos) {
      pos = 0;
      break;
    }
  }
  std::string tail = text->substr(pos == 0 ? 0 : pos + 1);
  std::string out;
  std::istringstream in(tail);
  for (std::string line; std::getline(in, line);) out += "    " + line + "\n";
  if (!out.empty()) out.pop_back();
  return out;
}

std::string safe_file_name(const std::string& key) {
  std::string out;
  for (char c : key) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '=') ? c : '_';
  return out;
}

class Runner {
 public:
  Runner(const Workflow& wf, const Graph& graph, const Plan& plan, Journal& journal, FileHashes& hashes, Disk& disk,
         Executor& executor, Progress& progress, const BuildOptions& options)
      : wf_(wf), g_(graph), plan_(plan), journal_(journal), hashes_(hashes), disk_(disk), exec_(executor),
        progress_(progress), opt_(options), n_(graph.jobs.size()) {}

  BuildResult run() {
    init();
    if (plan_.scheduled.empty()) return result_;
    info_ = collect_run_info();
    run_id_ = journal_.begin_run(info_.host, static_cast<long>(::getpid()), unix_now());
    for (;;) {
      if (!stopping_) start_ready();
      if (exec_.running() == 0 && (stopping_ || ready_.empty())) break;
      for (const auto& r : exec_.wait(std::chrono::milliseconds(250))) complete(r);
      if (exec_.interrupted() && !result_.interrupted) {
        result_.interrupted = stopping_ = true;
        progress_.message("flow: interrupted; stopping " + std::to_string(exec_.running()) + " running job(s)");
        exec_.cancel_all();
      }
      report_status();
    }
    progress_.close();
    result_.not_run = plan_.scheduled.size() - result_.ran - result_.cut_off - result_.failed;
    return result_;
  }

 private:
  enum class State : std::uint8_t { Idle, Waiting, Ready, Running, Done, Failed };

  void init() {
    state_.assign(n_, State::Idle);
    remaining_.assign(n_, 0);
    est_.assign(n_, -1);
    threads_.assign(n_, 1);
    started_at_.assign(n_, 0);
    consumers_left_.assign(g_.paths.size(), 0);
    target_.assign(g_.paths.size(), 0);
    for (FileId f : g_.targets) target_[f] = 1;
    for (JobId j : plan_.scheduled) state_[j] = State::Waiting;
    std::map<std::string, std::pair<double, int>> rule_history;
    for (const auto& [key, rec] : journal_.jobs())
      if (rec.status == JobRecord::Status::Done) {
        auto& h = rule_history[key.substr(0, key.find('['))];
        h.first += rec.wall_s;
        ++h.second;
      }
    for (JobId j : plan_.scheduled) {
      const GraphJob& job = g_.jobs[j];
      for (JobId d : job.deps)
        if (state_[d] == State::Waiting) ++remaining_[j];
      if (const JobRecord* rec = journal_.last_done(job.spec.key)) est_[j] = rec->wall_s;
      else if (auto h = rule_history.find(rule_name(j)); h != rule_history.end()) est_[j] = h->second.first / h->second.second;
      threads_[j] = std::max(1, std::min(job.spec.threads, opt_.cores));
      for (const auto& [name, amount] : job.spec.resources)
        if (auto limit = opt_.resources.find(name); limit != opt_.resources.end() && amount > limit->second)
          throw Error("job " + job.spec.key + " needs " + name + "=" + std::to_string(amount) + " but --resources allows " +
                      std::to_string(limit->second));
      std::vector<FileId> seen;
      for (FileId f : job.inputs)
        if (g_.temp[f] && std::find(seen.begin(), seen.end(), f) == seen.end()) {
          seen.push_back(f);
          ++consumers_left_[f];
        }
    }
    // Critical path with recorded durations (1 s when unknown), consumers first.
    priority_.assign(n_, 0);
    for (auto it = plan_.scheduled.rbegin(); it != plan_.scheduled.rend(); ++it) {
      double tail = 0;
      for (JobId c : g_.jobs[*it].consumers)
        if (state_[c] == State::Waiting) tail = std::max(tail, priority_[c]);
      priority_[*it] = (est_[*it] >= 0 ? est_[*it] : 1.0) + tail;
    }
    for (JobId j : plan_.scheduled)
      if (remaining_[j] == 0) make_ready(j);
  }

  const std::string& rule_name(JobId j) const { return wf_.rules[static_cast<std::size_t>(g_.jobs[j].spec.rule)].name; }

  void make_ready(JobId j) {
    state_[j] = State::Ready;
    auto pos = std::lower_bound(ready_.begin(), ready_.end(), j,
                                [&](JobId a, JobId b) { return priority_[a] > priority_[b]; });
    ready_.insert(pos, j);
  }

  bool fits(JobId j) const {
    if (threads_[j] > opt_.cores - cores_used_) return false;
    for (const auto& [name, amount] : g_.jobs[j].spec.resources)
      if (auto limit = opt_.resources.find(name); limit != opt_.resources.end()) {
        auto used = resources_used_.find(name);
        if (amount + (used == resources_used_.end() ? 0 : used->second) > limit->second) return false;
      }
    return true;
  }

  void start_ready() {
    for (bool progress = true; progress && !stopping_;) {
      progress = false;
      for (std::size_t i = 0; i < ready_.size() && !stopping_; ++i) {
        JobId j = ready_[i];
        if (plan_.need[j] == Need::Pending) {
          auto reasons = own_reasons(g_, wf_, journal_, hashes_, j, opt_.plan, true);
          if (reasons.empty()) {
            ready_.erase(ready_.begin() + static_cast<long>(i));
            finish_cut_off(j);
            progress = true;
            break;
          }
        }
        if (!fits(j)) continue;
        ready_.erase(ready_.begin() + static_cast<long>(i));
        launch(j);
        progress = true;
        break;
      }
    }
  }

  std::string log_path(JobId j) const {
    const GraphJob& job = g_.jobs[j];
    if (!job.spec.logs.empty()) return job.spec.logs.front();
    return opt_.state_dir + "/log/" + safe_file_name(job.spec.key) + ".log";
  }

  void launch(JobId j) {
    const GraphJob& job = g_.jobs[j];
    std::vector<std::string> tmp;
    for (FileId f : job.outputs) {
      const std::string& path = g_.paths[f];
      disk_.make_parent_dirs(path);
      tmp.push_back(temporary_output_path(path));
      disk_.remove(tmp.back());
      // An output in place is always the product of its recorded run; a failure leaves none.
      disk_.remove(path);
      hashes_.forget(f);
    }
    for (const auto& log : job.spec.logs) disk_.make_parent_dirs(log);
    std::string log = log_path(j);
    disk_.make_parent_dirs(log);
    ExecJob e;
    e.id = j;
    e.name = job.spec.key;
    e.command = render_command(wf_, job.spec, tmp, threads_[j]);
    e.log_path = log;
    e.threads = threads_[j];
    e.resources = job.spec.resources;
    started_at_[j] = unix_now();
    journal_.started(job.spec.key, run_id_, started_at_[j]);
    exec_.start(e);
    state_[j] = State::Running;
    cores_used_ += threads_[j];
    for (const auto& [name, amount] : job.spec.resources) resources_used_[name] += amount;
    progress_.started(job.spec.key);
  }

  void release(JobId j) {
    const GraphJob& job = g_.jobs[j];
    for (FileId f : job.inputs) {
      if (!g_.temp[f] || consumers_left_[f] == 0) continue;
      if (--consumers_left_[f] == 0) remove_temp(f);
    }
    for (FileId f : job.outputs)
      if (g_.temp[f] && consumers_left_[f] == 0) remove_temp(f);
    for (JobId c : job.consumers)
      if (state_[c] == State::Waiting && --remaining_[c] == 0) make_ready(c);
  }

  void remove_temp(FileId f) {
    if (opt_.keep_temp || target_[f]) return;
    if (disk_.remove(g_.paths[f])) hashes_.forget(f);
  }

  void finish_cut_off(JobId j) {
    state_[j] = State::Done;
    ++result_.cut_off;
    progress_.finished(g_.jobs[j].spec.key, "unchanged inputs, skipped", 0);
    release(j);
  }

  void complete(const ExecResult& r) {
    JobId j = static_cast<JobId>(r.id);
    const GraphJob& job = g_.jobs[j];
    cores_used_ -= threads_[j];
    for (const auto& [name, amount] : job.spec.resources) resources_used_[name] -= amount;
    observed_[rule_name(j)].first += r.wall_s;
    ++observed_[rule_name(j)].second;
    std::string problem;
    if (r.exit_status == 0) problem = collect_outputs(j, r);
    else problem = "exit status " + std::to_string(r.exit_status);
    if (problem.empty()) {
      state_[j] = State::Done;
      ++result_.ran;
      progress_.finished(job.spec.key, "done", r.wall_s);
      release(j);
      return;
    }
    for (FileId f : job.outputs) {
      disk_.remove(temporary_output_path(g_.paths[f]));
      disk_.remove(g_.paths[f]);
      hashes_.forget(f);
    }
    journal_.failed(job.spec.key, run_id_, r.exit_status);
    state_[j] = State::Failed;
    ++result_.failed;
    progress_.finished(job.spec.key, "FAILED", r.wall_s);
    if (!result_.interrupted) {
      std::string log = log_path(j);
      progress_.message("error: job " + job.spec.key + " failed: " + problem + "\n  command: " + job.command +
                        "\n  log: " + log + "\n" + log_tail(disk_, log, 15));
      if (!opt_.keep_going) {
        if (!stopping_) progress_.message("flow: not starting new jobs; waiting for the running ones (use --keep-going to go on)");
        stopping_ = true;
      }
    }
  }

  // Hashes and renames the outputs; returns what went wrong, or "".
  std::string collect_outputs(JobId j, const ExecResult& r) {
    const GraphJob& job = g_.jobs[j];
    std::vector<std::string> sources;
    for (FileId f : job.outputs) {
      std::string tmp = temporary_output_path(g_.paths[f]);
      if (disk_.stat(tmp).exists) sources.push_back(tmp);
      else if (disk_.stat(g_.paths[f]).exists) sources.push_back(g_.paths[f]);  // written in place
      else return "it did not write its output " + g_.paths[f] + " (write to the path {output} gives)";
    }
    JobRecord rec;
    rec.status = JobRecord::Status::Done;
    rec.run = run_id_;
    rec.wall_s = r.wall_s;
    std::vector<FileRecord> files;
    json outputs = json::object();
    for (std::size_t i = 0; i < job.outputs.size(); ++i) {
      const std::string& path = g_.paths[job.outputs[i]];
      auto digest = disk_.hash_file(sources[i]);
      if (!digest) return "its output " + sources[i] + " cannot be read";
      if (sources[i] != path) disk_.rename(sources[i], path);
      FileRecord file{disk_.stat(path), *digest};
      hashes_.set(job.outputs[i], file);
      files.push_back(file);
      rec.outputs.emplace_back(path, *digest);
      outputs[path] = to_hex(*digest);
    }
    auto sig = job_signature(g_, j, hashes_);
    if (!sig) return "an input of the job has disappeared";
    rec.signature = *sig;
    double end = unix_now();
    json wildcards = json::object();
    for (const auto& [k, v] : job.spec.wildcards) wildcards[k] = v;
    json p = {{"key", job.spec.key},
              {"rule", rule_name(j)},
              {"wildcards", wildcards},
              {"run", run_id_},
              {"command", job.command},
              {"shell", *job.shell},
              {"params", job.spec.params},
              {"inputs", digest_map(g_, job.inputs, hashes_)},
              {"programs", digest_map(g_, job.programs, hashes_)},
              {"outputs", outputs},
              {"log", log_path(j)},
              {"threads", threads_[j]},
              {"signature", to_hex(rec.signature)},
              {"git_commit", info_.git_commit},
              {"git_dirty", info_.git_dirty},
              {"host", info_.host},
              {"flow_version", info_.flow_version},
              {"start", iso_time(started_at_[j])},
              {"end", iso_time(end)},
              {"exit_status", r.exit_status},
              {"wall_s", std::round(r.wall_s * 1000) / 1000},
              {"peak_rss_kb", r.peak_rss_kb}};
    rec.provenance = p.dump();
    journal_.done(job.spec.key, std::move(rec), files);
    return "";
  }

  void report_status() {
    std::vector<std::string> running;
    double now = unix_now(), work = 0;
    // Without history, a job is guessed to take as long as its rule's jobs so far in this run, or
    // else as long as any job so far.
    double all_time = 0;
    int all_count = 0;
    for (const auto& [rule, o] : observed_) all_time += o.first, all_count += o.second;
    bool known = true;
    for (JobId j : plan_.scheduled) {
      if (state_[j] == State::Done || state_[j] == State::Failed) continue;
      double est = est_[j];
      if (est < 0)
        if (auto o = observed_.find(rule_name(j)); o != observed_.end()) est = o->second.first / o->second.second;
      if (est < 0 && all_count > 0) est = all_time / all_count;
      if (est < 0) known = false;
      if (state_[j] == State::Running) {
        running.push_back(g_.jobs[j].spec.key);
        est = std::max(0.0, est - (now - started_at_[j]));
      }
      work += std::max(0.0, est);
    }
    progress_.status(running, known ? work / opt_.cores : -1);
  }

  const Workflow& wf_;
  const Graph& g_;
  const Plan& plan_;
  Journal& journal_;
  FileHashes& hashes_;
  Disk& disk_;
  Executor& exec_;
  Progress& progress_;
  const BuildOptions& opt_;
  std::size_t n_;
  RunInfo info_;
  std::uint64_t run_id_ = 0;
  std::vector<State> state_;
  std::vector<std::uint32_t> remaining_, consumers_left_;
  std::vector<std::uint8_t> target_;
  std::vector<double> est_, priority_, started_at_;
  std::vector<int> threads_;
  std::vector<JobId> ready_;
  std::map<std::string, std::pair<double, int>> observed_;
  std::map<std::string, long long> resources_used_;
  int cores_used_ = 0;
  bool stopping_ = false;
  BuildResult result_;
};

}  // namespace

BuildResult run_build(const Workflow& wf, const Graph& graph, const Plan& plan, Journal& journal, FileHashes& hashes,
                      Disk& disk, Executor& executor, Progress& progress, const BuildOptions& options) {
  return Runner(wf, graph, plan, journal, hashes, disk, executor, progress, options).run();
}

}  // namespace flow
