#pragma once
// What SLURM and the job itself say about a job, and what the runner is told in the end.
// The controller's view comes from squeue (or sacct where accounting is kept); the job's own view
// is the status file its batch script writes after the command (exit status, node-local elapsed
// time, node name), which also proves that the job's files are visible on this machine.
#include <optional>
#include <string>
#include <vector>

namespace flow {

struct SlurmJobState {
  std::string id;  // "123", or "123_4" for task 4 of array job 123
  std::string state;  // COMPLETED, FAILED, TIMEOUT, ...
  std::string reason;
  std::string node;
  int exit_code = 0, signal = 0;
  double elapsed_s = -1;  // controller's run time (no clock comparison between hosts)
};

// squeue -h -r -t all -O "JobArrayID:|,State:|,Reason:|,NodeList:|,exit_code:|,TimeUsed:|"
extern const char* const kSqueueFormat;
std::vector<SlurmJobState> parse_squeue(const std::string& text);
// sacct -n -X -P -o JobID,State,ExitCode,NodeList,ElapsedRaw
extern const char* const kSacctFormat;
std::vector<SlurmJobState> parse_sacct(const std::string& text);
// "1:05", "2:03:04", "1-02:03:04" -> seconds; -1 when unparseable.
double parse_slurm_duration(const std::string& text);

bool is_terminal(const std::string& state);

struct TaskStatus {
  int exit_status = 0;
  double elapsed_s = 0;
  std::string node;
};
// "<exit status> <uptime at start> <uptime at end> <node>", written by the batch script.
std::optional<TaskStatus> parse_task_status(const std::string& text);

struct Outcome {
  int exit_status = 0;
  std::string summary;  // one line for the job's log; empty on plain success
};

struct OutcomeFacts {
  std::optional<SlurmJobState> slurm;  // absent: SLURM no longer knows the job
  std::optional<TaskStatus> status;    // absent: the batch script did not get to write it
  std::string slurm_output;            // what slurmstepd and the batch script printed
  std::string job_id;
  std::string requests;  // e.g. "--time=1 --mem=50M", quoted in advice
  bool cancelled_by_flow = false;
};

// Exit statuses: the command's own; 124 time limit (as coreutils timeout); 137 out of memory
// (as the kernel's OOM killer); 130 cancelled by flow (Ctrl-C); 143 cancelled or preempted by
// someone else; 255 node failure or a job SLURM lost.
Outcome classify(const OutcomeFacts& facts);

}  // namespace flow
