#pragma once
// What is handed to sbatch: the options a job's threads, resources and rule settings map to, and
// the batch script that runs one command (or, for a job array, the command of its task id) with
// bash -euo pipefail -c, exactly as the local executor would, then writes the status file.
#include <string>
#include <vector>

#include "flow/executor.h"
#include "flow/slurm_options.h"

namespace flow {

// The rule of a job key: "sim[b=K,r=0]" -> "sim".
std::string rule_of_key(const std::string& key);

// threads -> --cpus-per-task, resources mem_mb -> --mem=<n>M, runtime (minutes) -> --time=<n>,
// then partition, account and the extra flags. Jobs with equal options can share an array.
std::vector<std::string> sbatch_resource_options(const ExecJob& job, const SlurmRuleOptions& rule);

struct BatchTask {
  const ExecJob* job;
  std::string status_path;  // absolute; written as <path>.tmp then renamed
};

// Task i of the script runs tasks[i]; without an array the script runs task 0.
std::string batch_script(const std::vector<BatchTask>& tasks);

}  // namespace flow
