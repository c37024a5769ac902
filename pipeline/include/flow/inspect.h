#pragma once
// Read-only views of a planned graph: the dry-run listing with reasons, --summary, --dag (DOT)
// and --provenance (JSON records from the journal).
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flow/file_hashes.h"
#include "flow/graph.h"
#include "flow/journal.h"
#include "flow/plan.h"
#include "flow/workflow.h"

namespace flow {

void print_dry_run(std::ostream& out, const Workflow& wf, const Graph& graph, const Plan& plan);
void print_summary(std::ostream& out, const Workflow& wf, const Graph& graph, const Plan& plan, const Journal& journal,
                   FileHashes& hashes);
void print_dot(std::ostream& out, const Workflow& wf, const Graph& graph, const Plan& plan);

// {"last_run": N, "records": [...]}: every job's last completed record, or those that made `outputs`.
nlohmann::json provenance_report(const Journal& journal, const std::vector<std::string>& outputs);

}  // namespace flow
