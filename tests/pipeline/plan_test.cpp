// Planning and building entirely in memory: a fake executor "runs" each command by writing its
// words (and the content of the files they name) to the output, so outputs depend on params,
// commands and input content exactly as real programs' would.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "flow/build.h"
#include "flow/plan.h"
#include "memory_disk.h"

namespace flow {
namespace {

// "write OUT word..." -> OUT holds the words, each followed by the file it names if one exists.
class FakeExecutor final : public Executor {
 public:
  explicit FakeExecutor(testing::MemoryDisk& disk) : disk_(disk) {}
  void start(const ExecJob& job) override {
    std::istringstream in(job.command);
    std::string verb, out, word, content;
    in >> verb >> out;
    while (in >> word) {
      content += word;
      if (auto file = disk_.read_file(word)) content.append("=").append(*file);
      content += '\n';
    }
    if (verb == "write") disk_.write(out, content);
    done_.push_back(ExecResult{job.id, verb == "write" ? 0 : 1, 0.01, 0});
    commands.push_back(job.name);
  }
  std::vector<ExecResult> wait(std::chrono::milliseconds) override { return std::exchange(done_, {}); }
  bool interrupted() const override { return false; }
  void cancel_all() override {}
  std::size_t running() const override { return done_.size(); }
  std::vector<std::string> commands;

 private:
  testing::MemoryDisk& disk_;
  std::vector<ExecResult> done_;
};

const char* kWorkflow = R"(
configfile: "c.json"
rule all:
    input: expand("tab/{b}.txt", b=config["ballasts"])
rule sim:
    input: "scenario.txt"
    output: "sim/{b}/rep{r}.txt"
    params: m = config["materials"]["{b}"]
    shell: "write {output} {params.m} {input}"
rule table:
    input: sims = expand("sim/{{b}}/rep{r}.txt", r=config["reps"]), scratch = "scratch/{b}.tmp"
    output: "tab/{b}.txt"
    shell: "write {output} {input}"
rule scratch:
    input: "scenario.txt"
    output: temp("scratch/{b}.tmp")
    shell: "write {output} scratch {wildcards.b}"
)";

const char* kConfig = R"({"ballasts": ["K", "D"], "reps": [0, 1], "materials": {"K": {"E": 3e10}, "D": {"E": 6e10}}})";

class FlowPlan : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("flow_plan_" + std::to_string(::getpid()) + "_" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    disk.write("c.json", kConfig);
    disk.write("scenario.txt", "box 0.6 m");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  struct Outcome {
    std::vector<std::string> planned, ran;
    std::map<std::string, std::vector<std::string>> reasons;
    BuildResult result;
  };

  Outcome step(std::vector<std::string> overrides = {}, bool dry = false) {
    Workflow wf = load_workflow_source(disk, kWorkflow, "wf", ConfigOptions{{}, std::move(overrides)});
    Graph g = build_graph(wf, {}, disk);
    Journal journal((dir_ / "journal").string());
    if (!dry) journal.open_for_append();
    FileHashes hashes(g, journal, disk);
    Plan plan = make_plan(g, wf, journal, hashes, {});
    Outcome o;
    for (JobId j : plan.scheduled) {
      o.planned.push_back(g.jobs[j].spec.key);
      o.reasons[g.jobs[j].spec.key] = plan.reasons[j];
    }
    if (dry) return o;
    FakeExecutor exec(disk);
    Progress progress(stderr, false, plan.scheduled.size(), true);
    BuildOptions options;
    options.state_dir = dir_.string();
    o.result = run_build(wf, g, plan, journal, hashes, disk, exec, progress, options);
    o.ran = exec.commands;
    std::sort(o.ran.begin(), o.ran.end());
    return o;
  }

  testing::MemoryDisk disk;
  std::filesystem::path dir_;
};

TEST_F(FlowPlan, SecondRunDoesNothingAndReadsNoFile) {
  Outcome first = step();
  EXPECT_EQ(first.ran.size(), 8u);  // 4 sim + 2 scratch + 2 table
  EXPECT_TRUE(first.result.ok());
  EXPECT_FALSE(disk.read_file("scratch/K.tmp")) << "temp output removed after its consumer finished";
  int hashes_before = disk.hashes;
  Outcome second = step();
  EXPECT_TRUE(second.planned.empty());
  EXPECT_EQ(disk.hashes, hashes_before) << "unchanged files are recognised by their stat, not re-read";
}

TEST_F(FlowPlan, EditingOneMaterialRerunsExactlyItsJobs) {
  step();
  Outcome dry = step({"materials.K.E=2.8e10"}, true);
  std::vector<std::string> expected = {"sim[b=K,r=0]", "sim[b=K,r=1]", "scratch[b=K]", "table[b=K]"};
  std::vector<std::string> planned = dry.planned;
  std::sort(planned.begin(), planned.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(planned, expected) << "the deleted temp file is remade only because table[b=K] needs it";
  EXPECT_EQ(dry.reasons["sim[b=K,r=0]"], std::vector<std::string>{"params.m.E: 30000000000.0 -> 28000000000.0"});
  EXPECT_EQ(dry.reasons["scratch[b=K]"][0], "temp file needed again: scratch/K.tmp (by table[b=K])");
  Outcome run = step({"materials.K.E=2.8e10"});
  EXPECT_EQ(run.ran, expected);
  EXPECT_TRUE(step({"materials.K.E=2.8e10"}).planned.empty());
}

TEST_F(FlowPlan, TouchingAnInputReRunsNothingButChangingItDoes) {
  step();
  disk.touch("scenario.txt");
  int before = disk.hashes;
  EXPECT_TRUE(step().planned.empty());
  EXPECT_EQ(disk.hashes, before + 1) << "one re-hash of the touched file, then it is known again";
  disk.write("scenario.txt", "box 0.7 m");
  Outcome changed = step({}, true);
  EXPECT_EQ(changed.planned.size(), 8u);
  EXPECT_EQ(changed.reasons["sim[b=D,r=0]"], std::vector<std::string>{"input changed: scenario.txt"});
}

TEST_F(FlowPlan, ModifiedOrMissingOutputReruns) {
  step();
  disk.write("sim/D/rep1.txt", "edited by hand");
  disk.remove("tab/K.txt");
  Outcome dry = step({}, true);
  EXPECT_EQ(dry.reasons["sim[b=D,r=1]"], std::vector<std::string>{"output modified since flow made it: sim/D/rep1.txt"});
  EXPECT_EQ(dry.reasons["table[b=K]"], std::vector<std::string>{"output missing: tab/K.txt"});
}

}  // namespace
}  // namespace flow
