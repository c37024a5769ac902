#include "flow/plan.h"

#include <algorithm>

#include "flow/signature.h"

namespace flow {

std::vector<std::string> own_reasons(const Graph& graph, const Workflow& wf, const Journal& journal,
                                     FileHashes& hashes, JobId id, const PlanOptions& options,
                                     bool check_signature) {
  const GraphJob& job = graph.jobs[id];
  const std::string& rule = wf.rules[static_cast<std::size_t>(job.spec.rule)].name;
  std::vector<std::string> reasons;
  if (job.outputs.empty()) return {"no outputs: runs whenever it is requested"};
  if (options.force_all) reasons.push_back("forced (--forceall)");
  else if (options.force_rules.count(rule)) reasons.push_back("forced (--forcerun " + rule + ")");
  const JobRecord* rec = journal.job(job.spec.key);
  if (!rec) {
    reasons.push_back("no record of a previous run");
  } else if (rec->status == JobRecord::Status::Started) {
    reasons.push_back("incomplete: the run that started it was interrupted");
  } else if (rec->status == JobRecord::Status::Failed) {
    reasons.push_back("failed in the previous run");
  }
  for (FileId f : job.outputs) {
    if (!hashes.stat(f).exists) {
      if (!graph.temp[f]) reasons.push_back("output missing: " + graph.paths[f]);
      continue;
    }
    if (!rec || rec->status != JobRecord::Status::Done) continue;
    auto recorded = std::find_if(rec->outputs.begin(), rec->outputs.end(),
                                 [&](const auto& o) { return o.first == graph.paths[f]; });
    if (recorded == rec->outputs.end()) continue;  // renamed output: the signature differs
    auto now = hashes.digest(f);
    if (!now || *now != recorded->second) reasons.push_back("output modified since flow made it: " + graph.paths[f]);
  }
  if (rec && rec->status == JobRecord::Status::Done) {
    if (check_signature) {
      auto sig = job_signature(graph, id, hashes);
      if (sig && *sig != rec->signature)
        for (auto& r : explain_change(graph, id, hashes, rec->provenance, true)) reasons.push_back(std::move(r));
    } else {
      for (auto& r : explain_change(graph, id, hashes, rec->provenance, false)) reasons.push_back(std::move(r));
    }
  }
  return reasons;
}

namespace {

bool scheduled(Need n) { return n == Need::Run || n == Need::Pending; }

// Jobs of the --until rules and everything they depend on; the rest is left alone.
std::vector<std::uint8_t> until_mask(const Graph& graph, const Workflow& wf, const PlanOptions& options) {
  std::vector<std::uint8_t> keep(graph.jobs.size(), options.until_rules.empty() ? 1 : 0);
  if (options.until_rules.empty()) return keep;
  for (const auto& name : options.until_rules)
    if (!wf.rule_index.count(name)) throw Error("--until " + name + ": no such rule");
  bool any = false;
  for (JobId j = static_cast<JobId>(graph.jobs.size()); j-- > 0;) {
    const std::string& rule = wf.rules[static_cast<std::size_t>(graph.jobs[j].spec.rule)].name;
    if (options.until_rules.count(rule)) keep[j] = 1, any = true;
    if (keep[j])
      for (JobId d : graph.jobs[j].deps) keep[d] = 1;
  }
  if (!any) throw Error("--until: no job of the named rule(s) is needed for the requested targets");
  return keep;
}

}  // namespace

Plan make_plan(const Graph& graph, const Workflow& wf, const Journal& journal, FileHashes& hashes,
               const PlanOptions& options) {
  const std::size_t n = graph.jobs.size();
  Plan plan;
  plan.need.assign(n, Need::Fresh);
  plan.reasons.assign(n, {});
  auto keep = until_mask(graph, wf, options);

  auto mark_pending = [&](JobId j) {
    if (plan.need[j] != Need::Fresh) return;
    std::vector<std::string> why;
    for (FileId f : graph.jobs[j].inputs) {
      JobId p = graph.producer[f];
      if (p != kNone && scheduled(plan.need[p])) why.push_back("input will be regenerated: " + graph.paths[f]);
    }
    for (FileId f : graph.jobs[j].programs) {
      JobId p = graph.producer[f];
      if (p != kNone && scheduled(plan.need[p])) why.push_back("program will be rebuilt: " + graph.paths[f]);
    }
    if (!why.empty()) {
      plan.need[j] = Need::Pending;
      plan.reasons[j] = std::move(why);
    }
  };

  for (JobId j = 0; j < n; ++j) {
    const GraphJob& job = graph.jobs[j];
    if (!keep[j]) {
      plan.need[j] = Need::Excluded;
      continue;
    }
    if (!job.runnable()) continue;
    bool upstream = std::any_of(job.deps.begin(), job.deps.end(), [&](JobId d) { return scheduled(plan.need[d]); });
    auto reasons = own_reasons(graph, wf, journal, hashes, j, options, !upstream);
    if (!reasons.empty()) {
      plan.need[j] = Need::Run;
      plan.reasons[j] = std::move(reasons);
    } else if (upstream) {
      mark_pending(j);
    }
  }

  // A deleted temp file is made again only for a job that will run and needs it; that job's
  // producer runs, and so may everything downstream of it: repeat until nothing changes.
  for (bool changed = true; changed;) {
    changed = false;
    for (JobId j = static_cast<JobId>(n); j-- > 0;) {
      if (!scheduled(plan.need[j])) continue;
      auto needs = [&](FileId f) {
        JobId p = graph.producer[f];
        if (p == kNone || plan.need[p] != Need::Fresh || hashes.stat(f).exists) return;
        plan.need[p] = Need::Run;
        plan.reasons[p] = {"temp file needed again: " + graph.paths[f] + " (by " + graph.jobs[j].spec.key + ")"};
        changed = true;
      };
      for (FileId f : graph.jobs[j].inputs) needs(f);
      for (FileId f : graph.jobs[j].programs) needs(f);
    }
    if (changed)
      for (JobId j = 0; j < n; ++j)
        if (graph.jobs[j].runnable() && keep[j]) mark_pending(j);
  }

  for (JobId j = 0; j < n; ++j)
    if (scheduled(plan.need[j])) plan.scheduled.push_back(j);
  return plan;
}

}  // namespace flow
