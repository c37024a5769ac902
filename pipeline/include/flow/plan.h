#pragma once
// Decides what runs. A job runs for its own reasons (no record, incomplete, forced, output missing
// or modified, signature changed); a job downstream of one that runs is Pending: at run time it is
// checked again and skipped if its inputs came out byte-identical (early cutoff). A temp file that
// was deleted after use makes its producer run again only if some job that runs needs it.
#include <set>
#include <string>
#include <vector>

#include "flow/file_hashes.h"
#include "flow/graph.h"
#include "flow/journal.h"

namespace flow {

enum class Need : std::uint8_t { Fresh, Run, Pending, Excluded };

struct PlanOptions {
  bool force_all = false;
  std::set<std::string> force_rules;  // --forcerun
  std::set<std::string> until_rules;  // --until
};

struct Plan {
  std::vector<Need> need;
  std::vector<std::vector<std::string>> reasons;
  std::vector<JobId> scheduled;  // Run or Pending, topological order
};

Plan make_plan(const Graph& graph, const Workflow& wf, const Journal& journal, FileHashes& hashes,
               const PlanOptions& options);

// The job's own reasons to run, ignoring its upstream (also used again at run time).
std::vector<std::string> own_reasons(const Graph& graph, const Workflow& wf, const Journal& journal,
                                     FileHashes& hashes, JobId job, const PlanOptions& options,
                                     bool check_signature);

}  // namespace flow
