// The executor's bookkeeping against a scripted SLURM: what is submitted (arrays, names,
// options), how often SLURM is asked, and what the runner is told for each way a job can end.
// Batch scripts are run by bash here, as slurmd would run them, so status files are real.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "flow/slurm_executor.h"

namespace flow {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct Submission {
  std::vector<std::string> options;
  std::string script, id;
  std::string option(const std::string& name) const {
    for (const auto& o : options)
      if (o.rfind(name + "=", 0) == 0) return o.substr(name.size() + 1);
    return "";
  }
};

class FakeSlurm final : public SlurmClient {
 public:
  SubmitResult submit(const std::vector<std::string>& options, const std::string& script) override {
    ++submit_calls;
    if (!refuse.empty()) return {"", refuse};
    Submission s{options, script, std::to_string(next_id++)};
    submissions.push_back(s);
    return {s.id, ""};
  }
  std::optional<std::vector<SlurmJobState>> queue(const std::vector<std::string>&) override {
    ++queue_calls;
    if (queue_down) return std::nullopt;
    std::vector<SlurmJobState> out;
    for (const auto& [id, s] : states) out.push_back(s);
    return out;
  }
  std::optional<std::vector<SlurmJobState>> accounting(const std::vector<std::string>&) override { return std::nullopt; }
  std::string cancel(const std::vector<std::string>& ids) override {
    cancelled.insert(cancelled.end(), ids.begin(), ids.end());
    return "";
  }

  void set(const std::string& id, const std::string& state, const std::string& reason = "None") {
    SlurmJobState s;
    s.id = id;
    s.state = state;
    s.reason = reason;
    s.node = "n1";
    s.elapsed_s = 5;
    states[id] = s;
  }
  // Runs task `task` of a submission the way slurmd would; returns bash's exit status.
  int run(const Submission& s, int task) const {
    std::string out = s.option("--output");
    auto pct = out.find("%a");
    if (pct != std::string::npos) out.replace(pct, 2, std::to_string(task));
    std::string cmd = "cd '" + s.option("--chdir") + "' && SLURMD_NODENAME=n1 SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                      " bash '" + s.script + "' >'" + out + "' 2>&1";
    return std::system(cmd.c_str());
  }

  std::vector<Submission> submissions;
  std::map<std::string, SlurmJobState> states;
  std::vector<std::string> cancelled;
  std::string refuse;
  int next_id = 100, submit_calls = 0, queue_calls = 0;
  bool queue_down = false;
};

class SlurmExecutorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("flow_slurm_exec_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    old_ = fs::current_path();
    fs::current_path(dir_);
    opt_.poll_s = 0;
    opt_.status_wait_s = 2;  // long enough that no test job is taken for lost while the test sets it up
    opt_.submit_retry_s = 0;
    opt_.array_min = 3;
  }
  void TearDown() override {
    fs::current_path(old_);
    fs::remove_all(dir_);
  }
  ExecJob job(std::size_t id, const std::string& key, const std::string& command, long long mem_mb = 0) {
    ExecJob j;
    j.id = id;
    j.name = key;
    j.command = command;
    j.log_path = (dir_ / ("job" + std::to_string(id) + ".log")).string();
    if (mem_mb) j.resources = {{"mem_mb", mem_mb}};
    return j;
  }
  std::string read(const fs::path& p) const {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // Collects results until `n` arrived or 5 s passed.
  std::map<std::size_t, int> collect(SlurmExecutor& ex, std::size_t n) {
    std::map<std::size_t, int> got;
    auto end = std::chrono::steady_clock::now() + 5s;
    while (got.size() < n && std::chrono::steady_clock::now() < end)
      for (const auto& r : ex.wait(50ms)) got[r.id] = r.exit_status;
    return got;
  }

  fs::path dir_, old_;
  SlurmOptions opt_;
  FakeSlurm slurm_;
};

TEST_F(SlurmExecutorTest, LikeJobsOfOneRuleGoAsOneArrayAndFinishFromTheirStatusFiles) {
  SlurmExecutor ex(opt_, slurm_, ".flow");
  for (std::size_t i = 0; i < 4; ++i) ex.start(job(i, "sim[r=" + std::to_string(i) + "]", "echo " + std::to_string(i) + " > out" + std::to_string(i)));
  ex.start(job(4, "table", "echo t > table.txt"));
  ex.start(job(5, "sim[r=5]", "true", 500));  // other memory: not in the array (and 2 < array_min)
  ex.start(job(6, "sim[r=6]", "true", 500));
  EXPECT_EQ(ex.running(), 7u);
  EXPECT_TRUE(ex.wait(0ms).empty());
  ASSERT_EQ(slurm_.submissions.size(), 4u);
  const Submission& array = slurm_.submissions[0];
  EXPECT_EQ(array.option("--array"), "0-3");
  EXPECT_EQ(array.option("--job-name"), "sim[4 jobs]");
  EXPECT_EQ(array.option("--chdir"), dir_.string());
  EXPECT_EQ(array.option("--cpus-per-task"), "1");
  EXPECT_EQ(slurm_.submissions[1].option("--job-name"), "table");
  EXPECT_EQ(slurm_.submissions[1].option("--array"), "");
  EXPECT_EQ(slurm_.submissions[2].option("--job-name"), "sim[r=5]");
  EXPECT_EQ(slurm_.submissions[2].option("--mem"), "500M");

  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(slurm_.run(array, t), 0);
    slurm_.set("100_" + std::to_string(t), "RUNNING");  // status files count before SLURM says so
  }
  auto got = collect(ex, 4);
  EXPECT_EQ(got, (std::map<std::size_t, int>{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(read(dir_ / "out2"), "2\n");
  EXPECT_EQ(ex.running(), 3u);
  for (int s = 1; s < 4; ++s) {
    slurm_.run(slurm_.submissions[static_cast<std::size_t>(s)], 0);
    slurm_.set(slurm_.submissions[static_cast<std::size_t>(s)].id, "COMPLETED");
  }
  EXPECT_EQ(collect(ex, 3).size(), 3u);
  EXPECT_EQ(ex.running(), 0u);
  EXPECT_TRUE(fs::is_empty(dir_ / ".flow/slurm")) << "submission directories are removed once their jobs are reported";
}

TEST_F(SlurmExecutorTest, TimeLimitAndMemoryKillsAreReportedWithSlurmsWordsInTheLog) {
  SlurmExecutor ex(opt_, slurm_, ".flow");
  ExecJob slow = job(0, "slow", "sleep 1");
  slow.resources = {{"runtime", 1}};
  ex.start(slow);
  ex.start(job(1, "big", "true", 50));
  ex.wait(0ms);
  ASSERT_EQ(slurm_.submissions.size(), 2u);
  // What slurmstepd printed into the job's SLURM output (captured from slurm 22.05.8).
  std::ofstream(fs::path(slurm_.submissions[0].option("--output"))) << "slurmstepd-n1: error: *** JOB 100 ON n1 CANCELLED AT "
                                                                      "2026-12-12T09:17:05 DUE TO TIME LIMIT ***\n";
  std::ofstream(fs::path(slurm_.submissions[1].option("--output"))) << "slurmstepd-n1: error: Exceeded job memory limit\n";
  slurm_.set("100", "TIMEOUT", "TimeLimit");
  slurm_.set("101", "FAILED", "JobLaunchFailure");
  auto got = collect(ex, 2);
  EXPECT_EQ(got, (std::map<std::size_t, int>{{0, 124}, {1, 137}}));
  std::string log = read(dir_ / "job0.log");
  EXPECT_NE(log.find("flow: SLURM job 100 on n1 ended TIMEOUT (TimeLimit): it ran past its time limit (asked for --time=1)"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("DUE TO TIME LIMIT"), std::string::npos) << log;
  EXPECT_NE(read(dir_ / "job1.log").find("out of memory (asked for --mem=50M)"), std::string::npos) << read(dir_ / "job1.log");
}

TEST_F(SlurmExecutorTest, FailingCommandKeepsItsExitStatusAndItsOutput) {
  SlurmExecutor ex(opt_, slurm_, ".flow");
  ex.start(job(0, "bad[x=1]", "echo going wrong; exit 3"));
  ex.wait(0ms);
  EXPECT_NE(slurm_.run(slurm_.submissions[0], 0), 0);
  slurm_.set("100", "FAILED", "NonZeroExitCode");
  EXPECT_EQ(collect(ex, 1), (std::map<std::size_t, int>{{0, 3}}));
  std::string log = read(dir_ / "job0.log");
  EXPECT_EQ(log.rfind("going wrong\n", 0), 0u) << log;
  EXPECT_NE(log.find("ended FAILED (NonZeroExitCode): the command exited with status 3"), std::string::npos) << log;
}

TEST_F(SlurmExecutorTest, SqueueIsAskedAtMostOncePerPollInterval) {
  opt_.poll_s = 0.5;
  SlurmExecutor ex(opt_, slurm_, ".flow");
  ex.start(job(0, "a", "true"));
  slurm_.set("100", "RUNNING");
  auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < 1200ms) ex.wait(20ms);
  // Polls at 0, 0.5 and 1.0 s.
  EXPECT_EQ(slurm_.queue_calls, 3);
}

TEST_F(SlurmExecutorTest, ACompletedJobWhoseStatusFileNeverArrivesFailsAfterTheWait) {
  opt_.status_wait_s = 0.3;
  SlurmExecutor ex(opt_, slurm_, ".flow");
  ex.start(job(0, "a", "true"));
  ex.wait(0ms);
  slurm_.set("100", "COMPLETED");
  auto t0 = std::chrono::steady_clock::now();
  auto got = collect(ex, 1);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 300ms);
  EXPECT_EQ(got, (std::map<std::size_t, int>{{0, 255}}));
  EXPECT_NE(read(dir_ / "job0.log").find("never appeared here; is the working directory on a filesystem shared"),
            std::string::npos);
}

TEST_F(SlurmExecutorTest, AJobSlurmForgotIsReportedAsLost) {
  opt_.status_wait_s = 0;
  SlurmExecutor ex(opt_, slurm_, ".flow");
  ex.start(job(0, "a", "true"));
  EXPECT_EQ(collect(ex, 1), (std::map<std::size_t, int>{{0, 255}}));
  EXPECT_NE(read(dir_ / "job0.log").find("SLURM no longer lists the job and it left no status file"), std::string::npos);
}

TEST_F(SlurmExecutorTest, WhileSqueueIsDownStatusFilesStillFinishJobs) {
  SlurmExecutor ex(opt_, slurm_, ".flow");
  ex.start(job(0, "a", "true"));
  slurm_.queue_down = true;
  ex.wait(0ms);
  slurm_.run(slurm_.submissions[0], 0);
  EXPECT_EQ(collect(ex, 1), (std::map<std::size_t, int>{{0, 0}}));
}

TEST_F(SlurmExecutorTest, CancelAllScancelsSubmittedJobsAndDropsQueuedOnes) {
  SlurmExecutor ex(opt_, slurm_, ".flow");
  for (std::size_t i = 0; i < 3; ++i) ex.start(job(i, "sim[r=" + std::to_string(i) + "]", "sleep 100"));
  ex.start(job(3, "one", "sleep 100"));
  ex.wait(0ms);
  ex.start(job(4, "late", "true"));  // queued, never submitted
  for (int t = 0; t < 3; ++t) slurm_.set("100_" + std::to_string(t), "RUNNING");
  slurm_.set("101", "PENDING");
  ex.cancel_all();
  EXPECT_EQ(slurm_.cancelled, (std::vector<std::string>{"100", "101"})) << "an array is cancelled by its job id";
  EXPECT_EQ(slurm_.submit_calls, 2);
  for (int t = 0; t < 3; ++t) slurm_.set("100_" + std::to_string(t), "CANCELLED");
  slurm_.set("101", "CANCELLED");
  auto got = collect(ex, 5);
  EXPECT_EQ(got, (std::map<std::size_t, int>{{0, 130}, {1, 130}, {2, 130}, {3, 130}, {4, 130}}));
  EXPECT_NE(read(dir_ / "job4.log").find("not submitted to SLURM: flow was interrupted"), std::string::npos);
  EXPECT_NE(read(dir_ / "job3.log").find("cancelled by flow"), std::string::npos);
}

TEST_F(SlurmExecutorTest, ASignalStopsTheWaitAndCountsAsInterruption) {
  opt_.poll_s = 10;
  SlurmExecutor ex(opt_, slurm_, ".flow");
  ex.start(job(0, "a", "sleep 100"));
  slurm_.set("100", "RUNNING");
  ex.wait(0ms);
  ::kill(::getpid(), SIGINT);  // blocked by the executor, so it is only seen by wait()
  auto t0 = std::chrono::steady_clock::now();
  ex.wait(5s);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1s);
  EXPECT_TRUE(ex.interrupted());
  ex.cancel_all();
  slurm_.set("100", "CANCELLED");
}

TEST_F(SlurmExecutorTest, RefusedSubmissionFailsTheJobsWithSbatchsMessage) {
  slurm_.refuse = "sbatch failed (exit status 1): sbatch: error: invalid partition specified: nope";
  SlurmExecutor ex(opt_, slurm_, ".flow");
  ex.start(job(0, "a", "true"));
  EXPECT_EQ(collect(ex, 1), (std::map<std::size_t, int>{{0, 255}}));
  EXPECT_EQ(slurm_.submit_calls, 3) << "tried three times";
  std::string log = read(dir_ / "job0.log");
  EXPECT_NE(log.find("sbatch did not accept the job: sbatch failed (exit status 1): sbatch: error: invalid partition"),
            std::string::npos)
      << log;
}

TEST_F(SlurmExecutorTest, JobsLeftByAKilledRunnerAreCancelledByTheNextOne) {
  {
    SlurmExecutor first(opt_, slurm_, ".flow");
    first.start(job(0, "a", "sleep 100"));
    first.wait(0ms);
    slurm_.set("100", "RUNNING");
    // A killed runner neither cancels nor cleans up: copy its submission directory before the
    // destructor (which a kill -9 would not run) removes nothing but cancels.
    fs::copy(dir_ / ".flow/slurm", dir_ / "left", fs::copy_options::recursive);
  }
  fs::remove_all(dir_ / ".flow/slurm");
  fs::rename(dir_ / "left", dir_ / ".flow/slurm");
  slurm_.cancelled.clear();
  std::string notes;
  SlurmExecutor second(opt_, slurm_, ".flow", [&](const std::string& m) { notes += m; });
  EXPECT_EQ(slurm_.cancelled, std::vector<std::string>{"100"});
  EXPECT_NE(notes.find("cancelled SLURM job(s) 100, left behind by an earlier flow that was killed"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir_ / ".flow/slurm"));
}

}  // namespace
}  // namespace flow
