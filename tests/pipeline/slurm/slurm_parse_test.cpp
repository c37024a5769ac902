// SLURM's answers, parsed: the sample texts are what squeue and sacct of slurm-wlm 22.05.8
// (Debian 12) printed for jobs on the loopback cluster of scripts/slurm/start.
#include <gtest/gtest.h>

#include "flow/slurm_status.h"

namespace flow {
namespace {

TEST(SlurmParse, SqueueLinesGiveStateReasonNodeAndWaitStatus) {
  // Captured: a job that exited 3 (wait status 768), an array task, a time-out (signal 15), an
  // OOM kill through OverMemoryKill (signal 9), a pending job.
  const char* text =
      "1|FAILED|NonZeroExitCode|localhost|768|0:00|\n"
      "2_1|COMPLETED|None|localhost|0|0:01|\n"
      "3|TIMEOUT|TimeLimit|localhost|15|1:18|\n"
      "4|FAILED|JobLaunchFailure|localhost|9|0:01|\n"
      "5|PENDING|Priority||0|0:00|\n";
  auto jobs = parse_squeue(text);
  ASSERT_EQ(jobs.size(), 5u);
  EXPECT_EQ(jobs[0].id, "1");
  EXPECT_EQ(jobs[0].state, "FAILED");
  EXPECT_EQ(jobs[0].exit_code, 3);
  EXPECT_EQ(jobs[0].signal, 0);
  EXPECT_EQ(jobs[1].id, "2_1");
  EXPECT_EQ(jobs[1].node, "localhost");
  EXPECT_EQ(jobs[2].reason, "TimeLimit");
  EXPECT_EQ(jobs[2].signal, 15);
  EXPECT_DOUBLE_EQ(jobs[2].elapsed_s, 78.0);
  EXPECT_EQ(jobs[3].signal, 9);
  EXPECT_EQ(jobs[4].node, "");
  EXPECT_FALSE(is_terminal(jobs[4].state));
  EXPECT_TRUE(is_terminal(jobs[2].state));
}

TEST(SlurmParse, SacctRecordsUseCodeColonSignalAndFirstWordOfState) {
  // Format of sacct -n -X -P -o JobID,State,ExitCode,NodeList,ElapsedRaw (sacct(1)).
  auto jobs = parse_sacct("7_2|CANCELLED by 0|0:15|n01|12\n8|OUT_OF_MEMORY|0:125|n02|3\n");
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].id, "7_2");
  EXPECT_EQ(jobs[0].state, "CANCELLED");
  EXPECT_EQ(jobs[0].signal, 15);
  EXPECT_DOUBLE_EQ(jobs[0].elapsed_s, 12.0);
  EXPECT_EQ(jobs[1].exit_code, 0);
  EXPECT_EQ(jobs[1].signal, 125);
}

TEST(SlurmParse, DurationsInEverySlurmSpelling) {
  // squeue(1) TimeUsed: "days-hours:minutes:seconds"; shorter forms drop leading fields.
  EXPECT_DOUBLE_EQ(parse_slurm_duration("0:07"), 7);
  EXPECT_DOUBLE_EQ(parse_slurm_duration("12:34"), 754);
  EXPECT_DOUBLE_EQ(parse_slurm_duration("1:02:03"), 3723);
  EXPECT_DOUBLE_EQ(parse_slurm_duration("2-01:00:05"), 2 * 86400 + 3605);
  EXPECT_DOUBLE_EQ(parse_slurm_duration("1-02"), 86400 + 7200);
  EXPECT_DOUBLE_EQ(parse_slurm_duration("INVALID"), -1);
  EXPECT_DOUBLE_EQ(parse_slurm_duration("1:2:3:4"), -1);
}

TEST(SlurmParse, TaskStatusFileGivesExitStatusAndNodeLocalElapsedTime) {
  auto s = parse_task_status("3 1000.25 1012.75 node07\n");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->exit_status, 3);
  EXPECT_DOUBLE_EQ(s->elapsed_s, 12.5);
  EXPECT_EQ(s->node, "node07");
  EXPECT_FALSE(parse_task_status("3 1000.25"));
  EXPECT_FALSE(parse_task_status("0 20 10 n"));  // end before start: a torn or foreign file
}

SlurmJobState ended(const std::string& state, int code = 0, int sig = 0, const std::string& reason = "None") {
  SlurmJobState s;
  s.id = "42";
  s.state = state;
  s.reason = reason;
  s.node = "n1";
  s.exit_code = code;
  s.signal = sig;
  return s;
}

TEST(SlurmClassify, EachWayAJobCanEndHasItsOwnStatusAndWords) {
  OutcomeFacts f;
  f.job_id = "42";
  f.requests = "--time=1 --mem=50M";
  TaskStatus ok{0, 1.0, "n1"}, three{3, 1.0, "n1"};

  f.slurm = ended("COMPLETED");
  f.status = ok;
  EXPECT_EQ(classify(f).exit_status, 0);
  EXPECT_EQ(classify(f).summary, "");

  f.slurm = ended("FAILED", 3, 0, "NonZeroExitCode");
  f.status = three;
  Outcome o = classify(f);
  EXPECT_EQ(o.exit_status, 3);
  EXPECT_EQ(o.summary, "SLURM job 42 on n1 ended FAILED (NonZeroExitCode): the command exited with status 3");

  f.status.reset();
  f.slurm = ended("TIMEOUT", 0, 15, "TimeLimit");
  o = classify(f);
  EXPECT_EQ(o.exit_status, 124);
  EXPECT_NE(o.summary.find("ran past its time limit (asked for --time=1 --mem=50M)"), std::string::npos) << o.summary;

  f.slurm = ended("OUT_OF_MEMORY", 0, 125);
  EXPECT_EQ(classify(f).exit_status, 137);
  // Without cgroups SLURM says FAILED; slurmstepd's words in the job's output tell the truth.
  f.slurm = ended("FAILED", 0, 9, "JobLaunchFailure");
  f.slurm_output = "slurmstepd-localhost: error: Exceeded job memory limit\n";
  o = classify(f);
  EXPECT_EQ(o.exit_status, 137);
  EXPECT_NE(o.summary.find("out of memory"), std::string::npos) << o.summary;
  f.slurm_output.clear();
  EXPECT_EQ(classify(f).exit_status, 128 + 9);

  f.slurm = ended("NODE_FAIL");
  EXPECT_EQ(classify(f).exit_status, 255);
  f.slurm = ended("CANCELLED");
  EXPECT_EQ(classify(f).exit_status, 143);
  f.cancelled_by_flow = true;
  EXPECT_EQ(classify(f).exit_status, 130);
  f.cancelled_by_flow = false;

  f.slurm = ended("COMPLETED");
  o = classify(f);
  EXPECT_EQ(o.exit_status, 255) << "a success nobody can see here is not a success";
  EXPECT_NE(o.summary.find("shared"), std::string::npos);

  f.slurm.reset();
  EXPECT_EQ(classify(f).exit_status, 255);
  f.cancelled_by_flow = true;
  EXPECT_EQ(classify(f).exit_status, 130) << "cancelled, then purged by SLURM";
  f.cancelled_by_flow = false;
  f.status = three;
  EXPECT_EQ(classify(f).exit_status, 3);
}

}  // namespace
}  // namespace flow
