// End-to-end: the `flow` program on small workflows in temporary directories. Which jobs ran is
// read from the provenance records (flow --provenance), never from timing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "flow/lock.h"
#include "flow_process.h"

namespace flow {
namespace {

using testing::FlowRun;
using testing::Sandbox;
using Keys = std::set<std::string>;

const char* kConfig = R"({"ballasts": ["K", "D"], "reps": [0, 1],
  "materials": {"K": {"E": 3.0e10, "nu": 0.2}, "D": {"E": 6.0e10, "nu": 0.25}}})";

const char* kWorkflow = R"(configfile: "config.json"

rule all:
    input: expand("tables/{b}.txt", b=config["ballasts"])

rule sim:
    input: "scenario.txt"
    output: "sims/{b}/rep{r}.txt"
    params: material = config["materials"]["{b}"]
    shell: "echo {params.material} rep={wildcards.r} > {output}; cat {input} >> {output}"

rule table:
    input: expand("sims/{{b}}/rep{r}.txt", r=config["reps"])
    output: "tables/{b}.txt"
    shell: "cat {input} > {output}"
)";

void setup(const Sandbox& s, const std::string& workflow = kWorkflow) {
  s.write("Flowfile", workflow);
  s.write("config.json", kConfig);
  s.write("scenario.txt", "box 0.6 m\n");
}

Keys job_lines(const std::string& dry_run_output) {
  Keys keys;
  std::istringstream in(dry_run_output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("job ", 0) == 0) keys.insert(line.substr(4, line.find(' ', 4) - 4));
  return keys;
}

TEST(FlowEndToEnd, EditingOneParamRerunsExactlyTheDependentJobs) {
  Sandbox s;
  setup(s);
  ASSERT_EQ(s.flow("-j2").rc, 0);
  EXPECT_EQ(s.ran_in_last_run().size(), 6u);
  std::string edited = kConfig;
  edited.replace(edited.find("3.0e10"), 6, "2.8e10");
  s.write("config.json", edited);

  FlowRun dry = s.flow("-n");
  ASSERT_EQ(dry.rc, 0) << dry.err;
  Keys expected = {"sim[b=K,r=0]", "sim[b=K,r=1]", "table[b=K]"};
  EXPECT_EQ(job_lines(dry.out), expected) << dry.out;
  EXPECT_NE(dry.out.find("reason: params.material.E: 30000000000.0 -> 28000000000.0"), std::string::npos) << dry.out;
  EXPECT_NE(dry.out.find("reason: input will be regenerated: sims/K/rep0.txt"), std::string::npos) << dry.out;
  EXPECT_EQ(dry.out.find("command changed"), std::string::npos) << "the param explains the new command";

  ASSERT_EQ(s.flow("-j2").rc, 0);
  EXPECT_EQ(s.ran_in_last_run(), expected);
  EXPECT_NE(s.read("tables/K.txt").find("28000000000.0"), std::string::npos);
  FlowRun again = s.flow("");
  EXPECT_NE(again.err.find("nothing to be done"), std::string::npos) << again.err;
}

TEST(FlowEndToEnd, ConfigOverrideOnTheCommandLineActsLikeAnEdit) {
  Sandbox s;
  setup(s);
  ASSERT_EQ(s.flow("").rc, 0);
  FlowRun dry = s.flow("-n --config materials.D.nu=0.3");
  EXPECT_EQ(job_lines(dry.out), (Keys{"sim[b=D,r=0]", "sim[b=D,r=1]", "table[b=D]"})) << dry.out;
  EXPECT_NE(dry.out.find("params.material.nu: 0.25 -> 0.3"), std::string::npos) << dry.out;
}

TEST(FlowEndToEnd, TouchingReRunsNothingAndChangingACommandRerunsItsRule) {
  Sandbox s;
  setup(s);
  ASSERT_EQ(s.flow("").rc, 0);
  auto last = s.provenance()["last_run"];
  auto p = s.dir() / "scenario.txt";
  std::filesystem::last_write_time(p, std::filesystem::last_write_time(p) + std::chrono::seconds(5));
  FlowRun touched = s.flow("");
  EXPECT_EQ(touched.rc, 0);
  EXPECT_NE(touched.err.find("nothing to be done"), std::string::npos) << touched.err;
  EXPECT_EQ(s.provenance()["last_run"], last) << "no job ran";

  std::string changed = kWorkflow;
  changed.replace(changed.find("cat {input} > {output}"), 22, "cat {input} | sort > {output}");
  s.write("Flowfile", changed);
  FlowRun dry = s.flow("-n");
  EXPECT_EQ(job_lines(dry.out), (Keys{"table[b=K]", "table[b=D]"}));
  EXPECT_NE(dry.out.find("shell command changed: 'cat {input} > {output}' -> 'cat {input} | sort > {output}'"),
            std::string::npos)
      << dry.out;
  ASSERT_EQ(s.flow("").rc, 0);
  EXPECT_EQ(s.ran_in_last_run(), (Keys{"table[b=K]", "table[b=D]"}));
}

TEST(FlowEndToEnd, EarlyCutoffStopsAtByteIdenticalOutputs) {
  Sandbox s;
  s.write("Flowfile", R"(
rule all:
    input: "use.txt"
rule norm:
    output: "norm.txt"
    params: note = config["note"]
    shell: "echo same > {output}  # {params.note}"
rule use:
    input: "norm.txt"
    output: "use.txt"
    shell: "cat {input} {input} > {output}"
)");
  ASSERT_EQ(s.flow("--config note=first").rc, 0);
  FlowRun r = s.flow("--config note=second");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(s.ran_in_last_run(), Keys{"norm"});
  EXPECT_NE(r.err.find("1 ran, 1 skipped (inputs unchanged)"), std::string::npos) << r.err;
}

TEST(FlowEndToEnd, RebuiltProgramRerunsItsJobs) {
  Sandbox s;
  s.write("tool.sh", "#!/bin/sh\necho v1 > \"$1\"\n", true);
  s.write("Flowfile", "rule make:\n    output: \"out.txt\"\n    shell: \"./tool.sh {output}\"\n");
  ASSERT_EQ(s.flow("").rc, 0);
  s.write("tool.sh", "#!/bin/sh\necho v2 > \"$1\"\n", true);
  FlowRun dry = s.flow("-n");
  EXPECT_NE(dry.out.find("reason: code changed: tool.sh"), std::string::npos) << dry.out;
  ASSERT_EQ(s.flow("").rc, 0);
  EXPECT_EQ(s.read("out.txt"), "v2\n");
}

TEST(FlowEndToEnd, FailingCommandLeavesNoOutputAndShowsTheLogTail) {
  Sandbox s;
  s.write("Flowfile", R"(
rule all:
    input: "bad.txt", "good.txt"
rule bad:
    output: "bad.txt"
    shell: "echo 'about to fail'; echo partial > {output}; exit 3"
rule good:
    output: "good.txt"
    shell: "sleep 0.2; echo ok > {output}"
)");
  FlowRun r = s.flow("-j2 --keep-going");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("error: job bad failed: exit status 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("    about to fail"), std::string::npos) << r.err;
  EXPECT_FALSE(s.exists("bad.txt"));
  EXPECT_FALSE(s.exists(".flowtmp.bad.txt"));
  EXPECT_TRUE(s.exists("good.txt")) << "--keep-going lets independent jobs finish";
  FlowRun dry = s.flow("-n");
  EXPECT_EQ(job_lines(dry.out), Keys{"bad"});
  EXPECT_NE(dry.out.find("failed in the previous run"), std::string::npos) << dry.out;
}

// A zombie (state Z) counts as gone: it runs no code and is only waiting to be reaped.
bool gone_within(pid_t pid, double seconds) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    auto close = text.rfind(')');
    if (text.empty() || (close != std::string::npos && close + 2 < text.size() && text[close + 2] == 'Z')) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

const char* kPaused = R"(
rule all:
    input: "a.txt", "b.txt"
rule a:
    output: "a.txt"
    shell: "echo a > {output}"
rule b:
    input: "a.txt"
    output: "b.txt"
    shell: "echo begin > {output}; echo $$ > job.pid; touch started; while [ -e pause ]; do sleep 0.02; done; echo end >> {output}"
)";

TEST(FlowEndToEnd, KilledRunnerLeavesNothingTakenAsUpToDate) {
  Sandbox reference;
  reference.write("Flowfile", kPaused);
  ASSERT_EQ(reference.flow("").rc, 0);

  Sandbox s;
  s.write("Flowfile", kPaused);
  s.write("pause", "");
  pid_t runner = s.spawn("", "killed");
  ASSERT_TRUE(s.wait_for("started", 20)) << s.read(".killed_err");
  ::kill(runner, SIGKILL);
  ::waitpid(runner, nullptr, 0);
  pid_t job = static_cast<pid_t>(std::stol(s.read("job.pid")));
  EXPECT_TRUE(gone_within(job, 5.0)) << "the job's process group dies with the runner";
  std::filesystem::remove(s.dir() / "pause");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(s.exists("b.txt"));
  EXPECT_EQ(s.read(".flowtmp.b.txt"), "begin\n") << "nothing wrote after the kill";

  FlowRun dry = s.flow("-n");
  EXPECT_EQ(job_lines(dry.out), Keys{"b"}) << dry.out;
  EXPECT_NE(dry.out.find("incomplete"), std::string::npos) << dry.out;
  ASSERT_EQ(s.flow("").rc, 0);
  EXPECT_EQ(s.ran_in_last_run(), Keys{"b"});
  EXPECT_EQ(s.read("a.txt"), reference.read("a.txt"));
  EXPECT_EQ(s.read("b.txt"), reference.read("b.txt"));
  EXPECT_FALSE(s.exists(".flowtmp.b.txt"));
}

TEST(FlowEndToEnd, CtrlCStopsTheJobsAndLeavesAConsistentState) {
  Sandbox s;
  s.write("Flowfile", kPaused);
  s.write("pause", "");
  pid_t runner = s.spawn("", "interrupted");
  ASSERT_TRUE(s.wait_for("started", 20)) << s.read(".interrupted_err");
  pid_t job = static_cast<pid_t>(std::stol(s.read("job.pid")));
  ::kill(runner, SIGINT);
  int status = 0;
  ::waitpid(runner, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 130) << s.read(".interrupted_err");
  EXPECT_TRUE(gone_within(job, 1.0)) << "the runner waited for its jobs to stop";
  EXPECT_FALSE(s.exists("b.txt"));
  EXPECT_FALSE(s.exists(".flowtmp.b.txt"));
  std::filesystem::remove(s.dir() / "pause");
  FlowRun dry = s.flow("-n");
  EXPECT_EQ(job_lines(dry.out), Keys{"b"}) << dry.out;
  ASSERT_EQ(s.flow("").rc, 0);
  EXPECT_EQ(s.read("b.txt"), "begin\nend\n");
}

TEST(FlowEndToEnd, SecondRunnerIsRefusedAndAStaleLockIsCleared) {
  Sandbox s;
  s.write("Flowfile", kPaused);
  s.write("pause", "");
  pid_t first = s.spawn("", "first");
  ASSERT_TRUE(s.wait_for("started", 20)) << s.read(".first_err");
  FlowRun second = s.flow("");
  EXPECT_NE(second.rc, 0);
  EXPECT_NE(second.err.find("another flow runner (pid " + std::to_string(first)), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("is working in this directory"), std::string::npos) << second.err;
  std::filesystem::remove(s.dir() / "pause");
  int status = 0;
  ::waitpid(first, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 0) << s.read(".first_err");

  Sandbox t;
  setup(t);
  t.write(".flow/lock", "pid 999999999\nhost " + host_name() + "\nstarted yesterday\n");
  FlowRun r = t.flow("");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("cleared a stale lock left by pid 999999999"), std::string::npos) << r.err;
}

TEST(FlowEndToEnd, ForcerunAndUntil) {
  Sandbox s;
  setup(s);
  ASSERT_EQ(s.flow("--until sim").rc, 0);
  EXPECT_EQ(s.ran_in_last_run().size(), 4u);
  EXPECT_FALSE(s.exists("tables/K.txt"));
  ASSERT_EQ(s.flow("").rc, 0);
  EXPECT_EQ(s.ran_in_last_run(), (Keys{"table[b=K]", "table[b=D]"}));
  FlowRun forced = s.flow("--forcerun table");
  ASSERT_EQ(forced.rc, 0);
  EXPECT_EQ(s.ran_in_last_run(), (Keys{"table[b=K]", "table[b=D]"}));
}

TEST(FlowEndToEnd, SummaryDagAndProvenanceOfOneOutput) {
  Sandbox s;
  setup(s);
  ASSERT_EQ(s.flow("").rc, 0);
  FlowRun summary = s.flow("--summary");
  EXPECT_NE(summary.out.find("tables/K.txt\ttable\tok\t"), std::string::npos) << summary.out;
  FlowRun dag = s.flow("--dag");
  EXPECT_EQ(dag.out.rfind("digraph flow {", 0), 0u);
  FlowRun prov = s.flow("--provenance tables/D.txt");
  auto p = nlohmann::json::parse(prov.out);
  ASSERT_EQ(p["records"].size(), 1u);
  const auto& rec = p["records"][0];
  EXPECT_EQ(rec["rule"], "table");
  EXPECT_EQ(rec["exit_status"], 0);
  EXPECT_EQ(rec["inputs"].size(), 2u);
  for (const char* field : {"command", "params", "programs", "git_commit", "host", "start", "end", "wall_s", "peak_rss_kb"})
    EXPECT_TRUE(rec.contains(field)) << field;
  EXPECT_NE(s.flow("--provenance nothing.txt").rc, 0);
}

TEST(FlowEndToEnd, WorkflowErrorsReportFileLineColumn) {
  Sandbox s;
  s.write("Flowfile", "rule a:\n    output: \"x\"\n    shel: \"y\"\n");
  FlowRun r = s.flow("");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("Flowfile:3:5: unknown directive 'shel'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace flow
