// Integration: a real single-node SLURM on loopback (scripts/slurm/start: munged, slurmctld,
// slurmd from Debian's packages) runs small workflows through `flow --executor slurm`. The
// expected values are the same workflow's local run (outputs and provenance) and the exit
// statuses the SLURM executor documents (124 time limit, 137 out of memory, 130 cancelled).
// SLURM's shortest time limit is one minute and slurmctld checks limits every 30 s, so the
// time-out case alone takes 60-90 s.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "../flow_process.h"
#include "flow/slurm_process.h"

namespace flow {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::FlowRun;
using testing::Sandbox;

class LoopbackCluster : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::getuid() != 0)
      GTEST_SKIP() << "not root: slurmd must run as root to start jobs; run this test as root (CI does) to "
                      "exercise the SLURM executor";
    dir_ = fs::temp_directory_path() / ("flow_slurm_cluster_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    ProcessResult r = run_process({BALLAST_SOURCE_DIR "/scripts/slurm/start", dir_.string()}, 60s);
    ASSERT_EQ(r.exit_status, 0) << "SLURM did not start, so the SLURM executor cannot be tested:\n" << r.out << r.err;
    started_ = true;
    ::setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);
  }
  void TearDown() override {
    if (started_) run_process({BALLAST_SOURCE_DIR "/scripts/slurm/stop", dir_.string()}, 30s);
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // squeue lines "id|name|cpus|memory|time limit|state|comment|" for every job the cluster has seen.
  std::string jobs() const {
    return run_process({"squeue", "--noheader", "--array", "--states=all",
                        "--Format=JobArrayID:|,Name:|,cpus-per-task:|,MinMemory:|,TimeLimit:|,State:|,Comment:|"},
                       30s)
        .out;
  }

  fs::path dir_;
  bool started_ = false;
};

const char* kConfig = R"({"ballasts": ["K", "D"], "reps": [0, 1, 2]})";

const char* kWorkflow = R"(configfile: "config.json"

rule all:
    input: expand("tables/{b}.txt", b=config["ballasts"])

rule sim:
    input: "scenario.txt"
    output: "sims/{b}/rep{r}.txt"
    params: seed = "{r}"
    threads: 2
    resources: mem_mb = 200, runtime = 5
    shell: "echo {wildcards.b} seed={params.seed} omp=$OMP_NUM_THREADS > {output}; cat {input} >> {output}"

rule table:
    input: expand("sims/{{b}}/rep{r}.txt", r=config["reps"])
    output: "tables/{b}.txt"
    log: "logs/table_{b}.log"
    shell: "echo tabulating {wildcards.b}; cat {input} > {output}"
)";

void setup(const Sandbox& s, const std::string& workflow) {
  s.write("Flowfile", workflow);
  s.write("config.json", kConfig);
  s.write("scenario.txt", "box 0.6 m\n");
}

std::map<std::string, nlohmann::json> records_by_key(const nlohmann::json& provenance) {
  std::map<std::string, nlohmann::json> out;
  for (const auto& r : provenance["records"]) out[r["key"].get<std::string>()] = r;
  return out;
}

TEST_F(LoopbackCluster, SmallWorkflowThroughSlurmEqualsALocalRun) {
  Sandbox local, remote;
  setup(local, kWorkflow);
  setup(remote, kWorkflow);
  FlowRun l = local.flow("-j2");
  ASSERT_EQ(l.rc, 0) << l.err;
  remote.write("slurm.json", R"({"default": {"partition": "debug"}, "rules": {"table": {"flags": ["--comment=per-rule"]}}})");
  FlowRun r = remote.flow("--executor slurm --slurm-config slurm.json --slurm-flag=--comment=everywhere --slurm-poll 0.5 "
                          "--slurm-array-min 3");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("submitted 6 jobs of rule sim as SLURM array job"), std::string::npos) << r.err;

  for (const char* out : {"sims/K/rep0.txt", "sims/D/rep2.txt", "tables/K.txt", "tables/D.txt", "logs/table_K.log"})
    EXPECT_EQ(remote.read(out), local.read(out)) << out;
  EXPECT_EQ(remote.read("sims/K/rep1.txt"), "K seed=1 omp=2\nbox 0.6 m\n");

  auto lp = records_by_key(local.provenance()), rp = records_by_key(remote.provenance());
  ASSERT_EQ(rp.size(), 8u);
  ASSERT_EQ(lp.size(), rp.size());
  for (const auto& [key, rec] : lp) {
    ASSERT_TRUE(rp.count(key)) << key;
    // Everything but where and when it ran (host, times, durations, memory).
    for (const char* field : {"rule", "wildcards", "command", "shell", "params", "inputs", "programs", "outputs", "log",
                              "threads", "signature", "exit_status", "state", "git_commit"})
      EXPECT_EQ(rp[key][field], rec[field]) << key << " " << field;
  }

  // What SLURM was asked for: names that identify rule and wildcards, threads, memory, time, and
  // the flags given globally and per rule (sbatch keeps the last --comment).
  std::string listed = jobs();
  EXPECT_NE(listed.find("|sim[6 jobs]|2|200M|5:00|COMPLETED|everywhere|"), std::string::npos) << listed;
  EXPECT_NE(listed.find("|table[b=K]|1|"), std::string::npos) << listed;
  EXPECT_NE(listed.find("|COMPLETED|per-rule|"), std::string::npos) << listed;
  EXPECT_TRUE(fs::is_empty(remote.dir() / ".flow/slurm")) << "nothing left behind";

  FlowRun again = remote.flow("--executor slurm");
  EXPECT_EQ(again.rc, 0);
  EXPECT_NE(again.err.find("nothing to be done"), std::string::npos) << again.err;
  remote.write("config.json", R"({"ballasts": ["K", "D"], "reps": [0, 1, 2, 3]})");
  FlowRun more = remote.flow("--executor slurm --slurm-poll 0.5");
  ASSERT_EQ(more.rc, 0) << more.err;
  EXPECT_EQ(remote.ran_in_last_run(), (std::set<std::string>{"sim[b=K,r=3]", "sim[b=D,r=3]", "table[b=K]", "table[b=D]"}));
}

TEST_F(LoopbackCluster, FailureTimeLimitAndMemoryKillAreReportedAsSuch) {
  Sandbox s;
  setup(s, R"(
rule all:
    input: "ok.txt", "bad.txt", "slow.txt", "big.txt"
rule ok:
    output: "ok.txt"
    shell: "echo fine > {output}"
rule bad:
    output: "bad.txt"
    shell: "echo about to fail; touch {output}; exit 3"
rule slow:
    output: "slow.txt"
    resources: runtime = 1
    shell: "echo started; sleep 600; touch {output}"
rule big:
    output: "big.txt"
    resources: mem_mb = 50
    shell: "x=$(head -c 400M /dev/zero | tr '\\0' a); sleep 5; echo ${{#x}} > {output}"
)");
  auto t0 = std::chrono::steady_clock::now();
  FlowRun r = s.flow("--executor slurm -k --slurm-poll 1 all");
  double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("1 ran, 0 skipped (inputs unchanged), 3 failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error: job bad failed: exit status 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("    about to fail"), std::string::npos) << "the log's tail is shown\n" << r.err;
  EXPECT_NE(r.err.find("ended FAILED (NonZeroExitCode): the command exited with status 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error: job slow failed: exit status 124"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ended TIMEOUT (TimeLimit): it ran past its time limit (asked for --time=1)"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("DUE TO TIME LIMIT"), std::string::npos) << r.err;
  // slurmd samples memory every second (JobAcctGatherFrequency=task=1); the sleep holds 400 MB long enough.
  EXPECT_NE(r.err.find("error: job big failed: exit status 137"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("out of memory (asked for --mem=50M)"), std::string::npos) << r.err;
  EXPECT_GE(took, 60) << "SLURM's time limit is one minute";
  EXPECT_EQ(s.read("ok.txt"), "fine\n");
  EXPECT_FALSE(s.exists("bad.txt")) << "a failed job leaves no output";
  EXPECT_FALSE(s.exists("slow.txt"));
  auto recorded = records_by_key(s.provenance());
  EXPECT_EQ(recorded.size(), 1u);
  EXPECT_TRUE(recorded.count("ok"));
  std::string listed = jobs();
  EXPECT_NE(listed.find("|slow|1|"), std::string::npos) << listed;
  EXPECT_NE(listed.find("|TIMEOUT|"), std::string::npos) << listed;
}

TEST_F(LoopbackCluster, CtrlCCancelsEverySubmittedJob) {
  Sandbox s;
  setup(s, R"(
rule all:
    input: expand("w{i}.txt", i=[0, 1, 2, 3]), "single.txt"
rule wait:
    output: "w{i}.txt"
    shell: "sleep 600; touch {output}"
rule single:
    output: "single.txt"
    threads: 2
    shell: "sleep 600; touch {output}"
)");
  pid_t pid = s.spawn("--executor slurm --slurm-poll 0.5 --slurm-array-min 4 all", "run");
  auto deadline = std::chrono::steady_clock::now() + 30s;
  while (jobs().find("RUNNING") == std::string::npos && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(200ms);
  ASSERT_NE(jobs().find("RUNNING"), std::string::npos) << jobs();
  ::kill(pid, SIGINT);
  int status = 0;
  auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 30s);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << s.read(".run_err");
  std::string listed = jobs();
  EXPECT_EQ(listed.find("RUNNING"), std::string::npos) << listed;
  EXPECT_EQ(listed.find("PENDING"), std::string::npos) << listed;
  EXPECT_NE(listed.find("|wait[4 jobs]|"), std::string::npos) << listed;
  EXPECT_NE(listed.find("|single|2|"), std::string::npos) << listed;
  EXPECT_NE(listed.find("CANCELLED"), std::string::npos) << listed;
  EXPECT_NE(s.read(".run_err").find("flow: interrupted"), std::string::npos) << s.read(".run_err");
}

}  // namespace
}  // namespace flow
