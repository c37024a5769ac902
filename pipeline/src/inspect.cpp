#include "flow/inspect.h"

#include <algorithm>
#include <map>

#include "flow/provenance.h"

namespace flow {

using nlohmann::json;

namespace {

const std::string& rule_of(const Workflow& wf, const GraphJob& job) {
  return wf.rules[static_cast<std::size_t>(job.spec.rule)].name;
}

}  // namespace

void print_dry_run(std::ostream& out, const Workflow& wf, const Graph& graph, const Plan& plan) {
  std::map<std::string, std::size_t> counts;
  std::size_t pending = 0;
  for (JobId j : plan.scheduled) {
    const GraphJob& job = graph.jobs[j];
    ++counts[rule_of(wf, job)];
    if (plan.need[j] == Need::Pending) ++pending;
    out << "job " << job.spec.key << (plan.need[j] == Need::Pending ? "  (runs unless its inputs come out unchanged)" : "")
        << "\n";
    for (const auto& reason : plan.reasons[j]) out << "    reason: " << reason << "\n";
  }
  if (plan.scheduled.empty()) {
    out << "Nothing to be done: all " << graph.jobs.size() << " jobs are up to date.\n";
    return;
  }
  std::size_t width = 5;
  for (const auto& [rule, n] : counts) width = std::max(width, rule.size());
  out << "Job counts:\n";
  for (const auto& [rule, n] : counts) out << "    " << rule << std::string(width - rule.size() + 2, ' ') << n << "\n";
  out << "    total" << std::string(width - 3, ' ') << plan.scheduled.size() << "\n";
  if (pending)
    out << pending << " of them only if an input they use comes out different (early cutoff).\n";
  out << "This was a dry run: nothing was executed. Jobs are listed in an order they can run in.\n";
}

void print_summary(std::ostream& out, const Workflow& wf, const Graph& graph, const Plan& plan, const Journal& journal,
                   FileHashes& hashes) {
  out << "output\trule\tstate\tlast made\n";
  for (JobId j = 0; j < graph.jobs.size(); ++j) {
    const GraphJob& job = graph.jobs[j];
    const JobRecord* rec = journal.last_done(job.spec.key);
    std::string made = "-";
    if (rec) {
      json p = json::parse(rec->provenance, nullptr, false);
      if (p.is_object()) made = p.value("end", std::string("-"));
    }
    for (FileId f : job.outputs) {
      std::string state;
      switch (plan.need[j]) {
        case Need::Run: state = "will run: " + plan.reasons[j].front(); break;
        case Need::Pending: state = "may run: " + plan.reasons[j].front(); break;
        case Need::Excluded: state = hashes.stat(f).exists ? "ok (outside --until)" : "missing (outside --until)"; break;
        case Need::Fresh: state = hashes.stat(f).exists ? "ok" : "temp, removed after use"; break;
      }
      out << graph.paths[f] << "\t" << rule_of(wf, job) << "\t" << state << "\t" << made << "\n";
    }
  }
}

void print_dot(std::ostream& out, const Workflow& wf, const Graph& graph, const Plan& plan) {
  out << "digraph flow {\n  graph [rankdir=LR];\n  node [shape=box, style=\"rounded,filled\", fontname=sans];\n";
  for (JobId j = 0; j < graph.jobs.size(); ++j) {
    const GraphJob& job = graph.jobs[j];
    const char* color = plan.need[j] == Need::Run ? "#f4a582" : plan.need[j] == Need::Pending ? "#fddbc7" : "#e0e0e0";
    std::string label = rule_of(wf, job);
    for (const auto& [k, v] : job.spec.wildcards) label += "\\n" + k + "=" + v;
    std::string escaped;
    for (char c : label) escaped += c == '"' ? std::string("\\\"") : std::string(1, c);
    out << "  j" << j << " [label=\"" << escaped << "\", fillcolor=\"" << color << "\"];\n";
  }
  for (JobId j = 0; j < graph.jobs.size(); ++j)
    for (JobId d : graph.jobs[j].deps) out << "  j" << d << " -> j" << j << ";\n";
  out << "}\n";
}

json provenance_report(const Journal& journal, const std::vector<std::string>& outputs) {
  json records = json::array();
  std::vector<std::string> keys;
  for (const auto& [key, rec] : journal.jobs()) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  std::vector<std::string> found;
  for (const auto& key : keys) {
    const JobRecord* rec = journal.last_done(key);
    if (!rec) continue;
    bool wanted = outputs.empty();
    for (const auto& [path, hash] : rec->outputs)
      if (std::find(outputs.begin(), outputs.end(), path) != outputs.end()) {
        wanted = true;
        found.push_back(path);
      }
    if (!wanted) continue;
    json p = json::parse(rec->provenance, nullptr, false);
    if (!p.is_object()) continue;
    const JobRecord* now = journal.job(key);
    p["state"] = now->status == JobRecord::Status::Done      ? "complete"
                 : now->status == JobRecord::Status::Started ? "incomplete"
                                                             : "failed since";
    records.push_back(std::move(p));
  }
  for (const auto& path : outputs)
    if (std::find(found.begin(), found.end(), path) == found.end())
      throw Error("no provenance for " + path + ": flow has no record of making it");
  return json{{"last_run", journal.last_run()}, {"records", records}};
}

}  // namespace flow
