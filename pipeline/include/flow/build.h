#pragma once
// Runs a plan: critical-path-first greedy scheduling against a cores limit (and optional global
// resource limits), outputs written under temporary names and renamed on success, the journal
// updated before a job starts and after it ends, early cutoff for pending jobs, temp files
// removed once their last consumer has finished.
#include <map>
#include <string>

#include "flow/executor.h"
#include "flow/file_hashes.h"
#include "flow/graph.h"
#include "flow/journal.h"
#include "flow/plan.h"
#include "flow/progress.h"
#include "flow/workflow.h"

namespace flow {

struct BuildOptions {
  int cores = 1;
  bool keep_going = false;
  bool keep_temp = false;
  std::map<std::string, long long> resources;  // global limits, e.g. mem_mb=16000
  std::string state_dir = ".flow";
  PlanOptions plan;
};

struct BuildResult {
  std::size_t ran = 0, cut_off = 0, failed = 0, not_run = 0;
  bool interrupted = false;
  bool ok() const { return failed == 0 && not_run == 0 && !interrupted; }
};

// Where a job's output lives until the job has succeeded.
std::string temporary_output_path(const std::string& path);

BuildResult run_build(const Workflow& wf, const Graph& graph, const Plan& plan, Journal& journal, FileHashes& hashes,
                      Disk& disk, Executor& executor, Progress& progress, const BuildOptions& options);

}  // namespace flow
