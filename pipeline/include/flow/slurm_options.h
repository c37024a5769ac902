#pragma once
// How jobs are handed to SLURM: the sbatch settings (globally and per rule) and the executor's
// pacing. A JSON file (flow --slurm-config) gives them, e.g.
//   {"default": {"partition": "short", "account": "geo", "runtime": 60, "mem_mb": 2000},
//    "rules": {"simulate": {"partition": "long", "flags": ["--constraint=avx2"]}},
//    "poll_s": 10, "array_min": 8}
// A rule's own resources (mem_mb, runtime) win over these defaults; command-line options win
// over the file's "default".
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace flow {

struct SlurmRuleOptions {
  std::optional<std::string> partition, account;
  std::vector<std::string> flags;  // passed to sbatch verbatim, after flow's own options
  std::optional<long long> runtime_min, mem_mb;  // used when the rule has no such resource

  // This, with `over`'s settings taking precedence; flags are appended.
  SlurmRuleOptions overlaid(const SlurmRuleOptions& over) const;
};

struct SlurmOptions {
  SlurmRuleOptions defaults;
  std::map<std::string, SlurmRuleOptions> rules;
  double poll_s = 5;            // squeue is called at most once per poll_s
  std::size_t array_min = 8;    // at least this many like jobs of one rule go as one job array
  std::size_t array_max = 1000; // SLURM's default MaxArraySize is 1001
  double status_wait_s = 60;    // how long a finished job's status file may take to appear (NFS)
  double cancel_wait_s = 60;    // how long to wait for SLURM to confirm a scancel
  double submit_retry_s = 1;    // pause before the 2nd sbatch attempt, doubled before the 3rd

  SlurmRuleOptions for_rule(const std::string& rule) const;
};

// Reads the JSON file; every error names the file, the key and what was expected.
SlurmOptions load_slurm_options(const std::string& path);

}  // namespace flow
