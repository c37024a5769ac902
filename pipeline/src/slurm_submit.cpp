#include "flow/slurm_submit.h"

#include "flow/shell_template.h"

namespace flow {

std::string rule_of_key(const std::string& key) { return key.substr(0, key.find('[')); }

std::vector<std::string> sbatch_resource_options(const ExecJob& job, const SlurmRuleOptions& rule) {
  std::vector<std::string> o = {"--nodes=1", "--ntasks=1", "--cpus-per-task=" + std::to_string(job.threads)};
  std::optional<long long> mem = rule.mem_mb, runtime = rule.runtime_min;
  for (const auto& [name, amount] : job.resources) {
    if (name == "mem_mb") mem = amount;
    if (name == "runtime") runtime = amount;
  }
  if (mem) o.push_back("--mem=" + std::to_string(*mem) + "M");
  if (runtime) o.push_back("--time=" + std::to_string(*runtime));
  if (rule.partition) o.push_back("--partition=" + *rule.partition);
  if (rule.account) o.push_back("--account=" + *rule.account);
  o.insert(o.end(), rule.flags.begin(), rule.flags.end());
  return o;
}

std::string batch_script(const std::vector<BatchTask>& tasks) {
  std::string s =
      "#!/bin/bash\n"
      "# Written by flow. The commands are fully expanded: nothing on the node reads the workflow.\n"
      "task=${SLURM_ARRAY_TASK_ID:-0}\n"
      "case $task in\n";
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const ExecJob& j = *tasks[i].job;
    s += "  " + std::to_string(i) + ")  # " + j.name + "\n";
    s += "    log=" + shell_quote(j.log_path) + "\n";
    s += "    status=" + shell_quote(tasks[i].status_path) + "\n";
    s += "    threads=" + std::to_string(j.threads) + "\n";
    s += "    cmd=" + shell_quote(j.command) + " ;;\n";
  }
  s +=
      "  *) echo \"flow: this script has no task $task\" >&2; exit 2 ;;\n"
      "esac\n"
      // /proc/uptime is this node's monotonic clock: the elapsed time needs no clock agreement.
      "read -r t0 _ </proc/uptime\n"
      "OMP_NUM_THREADS=$threads bash -euo pipefail -c \"$cmd\" >\"$log\" 2>&1 </dev/null\n"
      "rc=$?\n"
      "read -r t1 _ </proc/uptime\n"
      "printf '%s %s %s %s\\n' \"$rc\" \"$t0\" \"$t1\" \"${SLURMD_NODENAME:-$HOSTNAME}\" >\"$status.tmp\" &&\n"
      "  mv -f \"$status.tmp\" \"$status\"\n"
      "exit $rc\n";
  return s;
}

}  // namespace flow
