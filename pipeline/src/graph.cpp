#include "flow/graph.h"

#include <algorithm>
#include <deque>

namespace flow {

FileId Graph::intern(const std::string& path) {
  auto [it, added] = file_ids.try_emplace(path, static_cast<FileId>(paths.size()));
  if (added) {
    paths.push_back(path);
    producer.push_back(kNone);
    temp.push_back(0);
  }
  return it->second;
}

namespace {

class Builder {
 public:
  Builder(const Workflow& wf, Disk& disk) : wf_(wf), disk_(disk) {}

  Graph run(const GraphOptions& options) {
    std::vector<std::string> targets = options.targets;
    if (targets.empty()) targets.push_back(wf_.rules[static_cast<std::size_t>(wf_.default_rule)].name);
    for (const auto& target : targets) {
      auto rule = wf_.rule_index.find(target);
      JobId job;
      if (rule != wf_.rule_index.end()) {
        const Rule& r = wf_.rules[static_cast<std::size_t>(rule->second)];
        if (!r.wildcards.empty())
          throw Error("target '" + target + "' is a rule with wildcards; name one of its output files instead");
        job = visit_job(rule->second, {}, "the command line");
      } else {
        std::string path = normalize_path(target);
        FileId file = g_.intern(path);
        g_.targets.push_back(file);
        job = resolve(file, "the command line");
        if (job == kNone && !disk_.stat(path).exists)
          throw Error("target '" + target + "' does not exist and no rule's output matches it");
      }
      if (job != kNone) g_.target_jobs.push_back(job);
    }
    finish_order();
    return std::move(g_);
  }

 private:
  // The producing job of a file, or kNone for a source file.
  JobId resolve(FileId file, const std::string& needed_by) {
    if (resolved_.size() <= file) resolved_.resize(g_.paths.size(), 0);
    if (resolved_[file]) return g_.producer[file];
    const std::string path = g_.paths[file];
    std::vector<std::pair<int, Wildcards>> candidates;
    Wildcards wc;
    for (const auto& rule : wf_.rules)
      for (const auto& out : rule.outputs)
        if (out.pattern.match(path, wc)) {
          candidates.emplace_back(rule.index, wc);
          break;
        }
    resolved_[file] = 1;
    if (candidates.empty()) return kNone;
    if (candidates.size() > 1) {
      // Keep the candidates that no other candidate is preferred over (ruleorder).
      std::vector<std::pair<int, Wildcards>> best;
      for (const auto& a : candidates) {
        bool beaten = std::any_of(candidates.begin(), candidates.end(),
                                  [&](const auto& b) { return wf_.preferred.count({b.first, a.first}); });
        if (!beaten) best.push_back(a);
      }
      if (best.size() != 1) {
        std::string names;
        for (const auto& c : (best.empty() ? candidates : best))
          names += (names.empty() ? "" : ", ") + wf_.rules[static_cast<std::size_t>(c.first)].name;
        throw Error("ambiguous: rules " + names + " can all produce " + path + " (needed by " + needed_by +
                    "); add `ruleorder: A > B` or constrain the wildcards");
      }
      candidates = std::move(best);
    }
    JobId job = visit_job(candidates[0].first, std::move(candidates[0].second), needed_by);
    return job;
  }

  JobId visit_job(int rule, Wildcards wildcards, const std::string& needed_by) {
    std::string key = job_key(wf_.rules[static_cast<std::size_t>(rule)].name, wildcards);
    if (auto it = index_.find(key); it != index_.end()) {
      if (state_[it->second] == 1) cycle(it->second, needed_by);
      return it->second;
    }
    JobId id = static_cast<JobId>(jobs_.size());
    index_.emplace(key, id);
    jobs_.emplace_back();
    state_.push_back(1);
    GraphJob job;
    job.spec = instantiate(wf_, rule, std::move(wildcards));
    job.has_shell = wf_.ast.rules[static_cast<std::size_t>(rule)].has_shell;
    for (std::size_t i = 0; i < job.spec.outputs.size(); ++i) {
      FileId f = g_.intern(job.spec.outputs[i]);
      if (g_.producer[f] != kNone && g_.producer[f] != id)
        throw Error("jobs " + jobs_[g_.producer[f]].spec.key + " and " + key + " both produce " + g_.paths[f]);
      g_.producer[f] = id;
      if (resolved_.size() <= f) resolved_.resize(g_.paths.size(), 0);
      resolved_[f] = 1;
      g_.temp[f] = job.spec.output_temp[i];
      job.outputs.push_back(f);
    }
    stack_.push_back(id);
    auto depend = [&](FileId f) {
      JobId dep = resolve(f, key);
      if (dep == kNone) return;
      if (state_[dep] == 1) cycle(dep, key);
      if (std::find(job.deps.begin(), job.deps.end(), dep) == job.deps.end()) job.deps.push_back(dep);
    };
    for (const auto& path : job.spec.inputs) {
      FileId f = g_.intern(path);
      job.inputs.push_back(f);
      depend(f);
      if (g_.producer[f] == kNone && !disk_.stat(path).exists)
        throw Error("missing input " + path + " of job " + key + ": no rule produces it and it does not exist");
    }
    for (const auto& path : job.spec.programs) {
      FileId f = g_.intern(path);
      job.programs.push_back(f);
      depend(f);
      if (g_.producer[f] == kNone && !disk_.stat(path).exists)
        throw Error("missing program " + path + " of job " + key + ": no rule produces it and it does not exist");
    }
    if (job.has_shell) {
      job.command = render_command(wf_, job.spec, job.spec.outputs, job.spec.threads);
      job.shell = &wf_.ast.rules[static_cast<std::size_t>(rule)].shell;
      detect_programs(job);
    }
    stack_.pop_back();
    jobs_[id] = std::move(job);
    state_[id] = 2;
    order_.push_back(id);
    return id;
  }

  // Words of the command that name existing executable files count as programs, so rebuilding a
  // binary reruns the jobs that call it even when the rule does not declare it.
  void detect_programs(GraphJob& job) {
    const std::string& cmd = job.command;
    std::size_t i = 0;
    while (i < cmd.size()) {
      while (i < cmd.size() && std::string_view(" \t\n;&|()<>'\"`").find(cmd[i]) != std::string_view::npos) ++i;
      std::size_t start = i;
      while (i < cmd.size() && std::string_view(" \t\n;&|()<>'\"`").find(cmd[i]) == std::string_view::npos) ++i;
      if (i == start) continue;
      std::string word = cmd.substr(start, i - start);
      if (word.find('/') == std::string::npos || word.find('=') != std::string::npos) continue;
      std::string path = normalize_path(word);
      auto known = g_.file_ids.find(path);
      if (known != g_.file_ids.end()) {
        FileId f = known->second;
        auto has = [&](const std::vector<FileId>& v) { return std::find(v.begin(), v.end(), f) != v.end(); };
        if (has(job.inputs) || has(job.outputs) || has(job.programs)) continue;
      }
      FileStat st = disk_.stat(path);
      if (!st.exists || !st.regular || !st.executable) continue;
      job.programs.push_back(g_.intern(path));
    }
  }

  [[noreturn]] void cycle(JobId back_to, const std::string& needed_by) {
    std::string chain;
    bool on = false;
    for (JobId j : stack_) {
      if (j == back_to) on = true;
      if (on) chain += jobs_key(j) + " -> ";
    }
    chain += jobs_key(back_to);
    (void)needed_by;
    throw Error("cycle in the workflow: " + chain + " (each needs an output of the next)");
  }

  std::string jobs_key(JobId j) {
    for (const auto& [key, id] : index_)
      if (id == j) return key;
    return "?";
  }

  // Post-order of the depth-first visit is already topological; renumber jobs into that order.
  void finish_order() {
    std::vector<JobId> new_id(jobs_.size());
    for (std::size_t i = 0; i < order_.size(); ++i) new_id[order_[i]] = static_cast<JobId>(i);
    g_.jobs.resize(jobs_.size());
    for (std::size_t old = 0; old < jobs_.size(); ++old) {
      GraphJob& job = jobs_[old];
      for (auto& d : job.deps) d = new_id[d];
      g_.jobs[new_id[old]] = std::move(job);
    }
    for (auto& p : g_.producer)
      if (p != kNone) p = new_id[p];
    for (auto& t : g_.target_jobs) t = new_id[t];
    for (JobId j = 0; j < g_.jobs.size(); ++j)
      for (JobId d : g_.jobs[j].deps) g_.jobs[d].consumers.push_back(j);
  }

  const Workflow& wf_;
  Disk& disk_;
  Graph g_;
  std::deque<GraphJob> jobs_;  // grows without moving jobs
  std::vector<std::uint8_t> state_;  // 1 visiting, 2 done
  std::vector<std::uint8_t> resolved_;
  std::unordered_map<std::string, JobId> index_;
  std::vector<JobId> stack_, order_;
};

}  // namespace

Graph build_graph(const Workflow& wf, const GraphOptions& options, Disk& disk) {
  return Builder(wf, disk).run(options);
}

}  // namespace flow
