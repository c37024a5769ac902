#include "flow/slurm_status.h"

#include <cstdlib>
#include <sstream>

namespace flow {

const char* const kSqueueFormat = "JobArrayID:|,State:|,Reason:|,NodeList:|,exit_code:|,TimeUsed:|";
const char* const kSacctFormat = "JobID,State,ExitCode,NodeList,ElapsedRaw";

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    auto end = line.find(sep, start);
    fields.push_back(line.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return fields;
    start = end + 1;
  }
}

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

bool to_int(const std::string& s, int& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (*end != '\0') return false;
  out = static_cast<int>(v);
  return true;
}

bool contains(const std::string& text, const char* what) { return text.find(what) != std::string::npos; }

}  // namespace

double parse_slurm_duration(const std::string& text) {
  std::string t = trim(text);
  int days = 0;
  auto dash = t.find('-');
  if (dash != std::string::npos) {
    if (!to_int(t.substr(0, dash), days) || days < 0) return -1;
    t = t.substr(dash + 1);
  }
  auto parts = split(t, ':');
  if (parts.size() > 3) return -1;
  double total = 0;
  for (const auto& p : parts) {
    int v = 0;
    if (!to_int(p, v) || v < 0) return -1;
    total = total * 60 + v;
  }
  // With days SLURM writes D-HH[:MM[:SS]], without them [[HH:]MM:]SS.
  if (dash != std::string::npos) total *= parts.size() == 1 ? 3600 : parts.size() == 2 ? 60 : 1;
  return days * 86400.0 + total;
}

std::vector<SlurmJobState> parse_squeue(const std::string& text) {
  std::vector<SlurmJobState> jobs;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    auto f = split(trim(line), '|');
    if (f.size() < 6) continue;
    SlurmJobState s;
    s.id = trim(f[0]);
    s.state = trim(f[1]);
    s.reason = trim(f[2]);
    s.node = trim(f[3]);
    int raw = 0;  // a wait(2) status
    if (to_int(trim(f[4]), raw)) {
      s.exit_code = (raw >> 8) & 0xff;
      s.signal = raw & 0x7f;
    }
    s.elapsed_s = parse_slurm_duration(f[5]);
    if (!s.id.empty() && !s.state.empty()) jobs.push_back(s);
  }
  return jobs;
}

std::vector<SlurmJobState> parse_sacct(const std::string& text) {
  std::vector<SlurmJobState> jobs;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    auto f = split(trim(line), '|');
    if (f.size() < 5) continue;
    SlurmJobState s;
    s.id = f[0];
    s.state = f[1].substr(0, f[1].find(' '));  // "CANCELLED by 0"
    s.node = f[3];
    auto colon = f[2].find(':');
    if (colon != std::string::npos) {
      to_int(f[2].substr(0, colon), s.exit_code);
      to_int(f[2].substr(colon + 1), s.signal);
    }
    int elapsed = 0;
    if (to_int(f[4], elapsed)) s.elapsed_s = elapsed;
    if (!s.id.empty() && !s.state.empty()) jobs.push_back(s);
  }
  return jobs;
}

bool is_terminal(const std::string& state) {
  static const char* const kEnded[] = {"COMPLETED", "FAILED",    "TIMEOUT",  "CANCELLED", "NODE_FAIL",
                                       "OUT_OF_MEMORY", "PREEMPTED", "BOOT_FAIL", "DEADLINE",  "SPECIAL_EXIT",
                                       "REVOKED"};
  for (const char* s : kEnded)
    if (state == s) return true;
  return false;
}

std::optional<TaskStatus> parse_task_status(const std::string& text) {
  std::istringstream in(text);
  TaskStatus s;
  double t0 = 0, t1 = 0;
  if (!(in >> s.exit_status >> t0 >> t1 >> s.node) || t1 < t0) return std::nullopt;
  s.elapsed_s = t1 - t0;
  return s;
}

Outcome classify(const OutcomeFacts& f) {
  const std::string who = "SLURM job " + f.job_id;
  const std::string where = f.slurm && !f.slurm->node.empty() ? " on " + f.slurm->node
                            : f.status                        ? " on " + f.status->node
                                                              : "";
  const std::string asked = f.requests.empty() ? "" : " (asked for " + f.requests + ")";
  if (!f.slurm) {
    if (f.status) {
      if (f.status->exit_status == 0) return {0, ""};
      return {f.status->exit_status, who + where + ": the command exited with status " + std::to_string(f.status->exit_status)};
    }
    if (f.cancelled_by_flow) return {130, who + ": cancelled by flow"};
    return {255, who + ": SLURM no longer lists the job and it left no status file; the node may have failed, "
                     "or the job was purged before flow saw it end (check sacct or the slurmctld log)"};
  }
  const SlurmJobState& s = *f.slurm;
  const std::string ended = who + where + " ended " + s.state + (s.reason.empty() || s.reason == "None" ? "" : " (" + s.reason + ")");
  bool oom_message = contains(f.slurm_output, "xceeded job memory limit") || contains(f.slurm_output, "exceeded memory limit") ||
                     contains(f.slurm_output, "oom-kill") || contains(f.slurm_output, "oom_kill");
  if (s.state == "OUT_OF_MEMORY" || (s.state != "COMPLETED" && oom_message))
    return {137, ended + ": out of memory" + asked + "; raise the rule's resources: mem_mb=..."};
  if (s.state == "TIMEOUT" || s.state == "DEADLINE")
    return {124, ended + ": it ran past its time limit" + asked + "; raise the rule's resources: runtime=... (minutes)"};
  if (s.state == "NODE_FAIL" || s.state == "BOOT_FAIL")
    return {255, ended + ": the node failed; the outputs were not trusted"};
  if (s.state == "CANCELLED")
    return f.cancelled_by_flow ? Outcome{130, ended + ": cancelled by flow"}
                               : Outcome{143, ended + ": cancelled by someone other than flow (scancel)"};
  if (s.state == "PREEMPTED") return {143, ended + ": preempted by a higher-priority job"};
  if (f.status) {
    if (f.status->exit_status == 0) return {0, ""};
    return {f.status->exit_status, ended + ": the command exited with status " + std::to_string(f.status->exit_status)};
  }
  if (s.state == "COMPLETED")
    return {255, ended + ", but its status file never appeared here; is the working directory on a filesystem "
                         "shared with the nodes?"};
  int status = s.signal != 0 ? 128 + s.signal : s.exit_code != 0 ? s.exit_code : 255;
  return {status, ended + ": " + (s.signal != 0 ? "killed by signal " + std::to_string(s.signal)
                                                : "the batch script exited with status " + std::to_string(s.exit_code))};
}

}  // namespace flow
