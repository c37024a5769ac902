#pragma once
// The job graph: files interned once, each with its producing job; jobs in topological order.
// Built backwards from the requested targets by matching paths against rules' output patterns.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "flow/disk.h"
#include "flow/job.h"
#include "flow/workflow.h"

namespace flow {

using FileId = std::uint32_t;
using JobId = std::uint32_t;
inline constexpr std::uint32_t kNone = ~0u;

struct GraphJob {
  JobInstance spec;
  std::string command;  // with the final output names: what the signature covers
  const std::string* shell = nullptr;  // the rule's template, for explaining what changed
  std::vector<FileId> inputs, outputs, programs;  // programs: declared plus detected in the command
  std::vector<JobId> deps, consumers;              // unique producer / consumer jobs
  bool runnable() const { return !outputs.empty() || has_shell; }
  bool has_shell = false;
};

struct Graph {
  std::vector<std::string> paths;
  std::vector<JobId> producer;  // per file
  std::vector<std::uint8_t> temp;
  std::unordered_map<std::string, FileId> file_ids;
  std::vector<GraphJob> jobs;    // topological: a job's deps come before it
  std::vector<FileId> targets;   // requested files (kept even when temp)
  std::vector<JobId> target_jobs;

  FileId intern(const std::string& path);
};

struct GraphOptions {
  // A rule name or a path each; empty means the default rule.
  std::vector<std::string> targets;
};

Graph build_graph(const Workflow& wf, const GraphOptions& options, Disk& disk);

}  // namespace flow
