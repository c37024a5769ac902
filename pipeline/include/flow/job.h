#pragma once
// A rule applied to one set of wildcard values: every path, param and the command fully expanded.
// This is what an executor receives; nothing in it refers back to the workflow file.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "flow/pattern.h"
#include "flow/workflow.h"

namespace flow {

struct NamedRange {
  std::string name;
  std::size_t begin = 0, end = 0;
};

struct JobInstance {
  int rule = 0;
  Wildcards wildcards;
  std::string key;  // rule[name=value,...], the job's identity in the journal
  std::vector<std::string> inputs, outputs, logs, programs;
  std::vector<NamedRange> input_names, output_names, log_names;
  std::vector<bool> output_temp;
  nlohmann::json params;    // object: name -> value
  std::string params_json;  // canonical (sorted keys, shortest round-trip numbers)
  int threads = 1;
  std::vector<std::pair<std::string, long long>> resources;
};

std::string job_key(const std::string& rule, const Wildcards& wildcards);
std::string normalize_path(std::string path);

JobInstance instantiate(const Workflow& wf, int rule, Wildcards wildcards);

// `outputs` replaces job.outputs so the executed command can write to temporary names.
std::string render_command(const Workflow& wf, const JobInstance& job, const std::vector<std::string>& outputs,
                           int threads);

}  // namespace flow
