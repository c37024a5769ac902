#include "flow/slurm_client.h"

#include "flow/slurm_process.h"

namespace flow {

namespace {

std::string joined(const std::vector<std::string>& ids) {
  std::string s;
  for (const auto& id : ids) s += (s.empty() ? "" : ",") + id;
  return s;
}

std::string last_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  auto nl = text.rfind('\n');
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

std::string describe_failure(const std::string& tool, const ProcessResult& r) {
  if (r.timed_out) return tool + " did not answer in time (is slurmctld reachable?)";
  std::string msg = last_line(r.err.empty() ? r.out : r.err);
  return tool + " failed (exit status " + std::to_string(r.exit_status) + ")" + (msg.empty() ? "" : ": " + msg);
}

}  // namespace

SubmitResult SlurmCli::submit(const std::vector<std::string>& options, const std::string& script) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(script);
  ProcessResult r = run_process(argv, deadline_);
  SubmitResult s;
  std::string id = last_line(r.out);
  id = id.substr(0, id.find(';'));  // "<id>;<cluster>" on federations
  if (r.exit_status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    s.error = describe_failure("sbatch", r);
  else s.job_id = id;
  return s;
}

std::optional<std::vector<SlurmJobState>> SlurmCli::queue(const std::vector<std::string>& job_ids) {
  ProcessResult r = run_process({"squeue", "--noheader", "--array", "--states=all", "--jobs=" + joined(job_ids),
                                 "--Format=" + std::string(kSqueueFormat)},
                                deadline_);
  // squeue refuses a list in which no job is known any more; that is an answer, not a failure.
  if (r.exit_status != 0 && r.err.find("Invalid job id") != std::string::npos) return std::vector<SlurmJobState>{};
  if (r.exit_status != 0) return std::nullopt;
  return parse_squeue(r.out);
}

std::optional<std::vector<SlurmJobState>> SlurmCli::accounting(const std::vector<std::string>& job_ids) {
  if (accounting_off_) return std::nullopt;
  ProcessResult r = run_process({"sacct", "--noheader", "--allocations", "--parsable2", "--jobs=" + joined(job_ids),
                                 "--format=" + std::string(kSacctFormat)},
                                deadline_);
  if (r.exit_status != 0) {
    if (r.err.find("accounting storage is disabled") != std::string::npos) accounting_off_ = true;
    return std::nullopt;
  }
  return parse_sacct(r.out);
}

std::string SlurmCli::cancel(const std::vector<std::string>& job_ids) {
  std::vector<std::string> argv = {"scancel"};
  argv.insert(argv.end(), job_ids.begin(), job_ids.end());
  ProcessResult r = run_process(argv, deadline_);
  return r.exit_status == 0 ? "" : describe_failure("scancel", r);
}

}  // namespace flow
