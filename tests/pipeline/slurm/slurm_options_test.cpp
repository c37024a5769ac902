// The sbatch options a job maps to, the settings file and its error messages, and the batch
// script run by bash here (as slurmd would run it) without a cluster.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "flow/error.h"
#include "flow/slurm_options.h"
#include "flow/slurm_status.h"
#include "flow/slurm_submit.h"

namespace flow {
namespace {

namespace fs = std::filesystem;
using Words = std::vector<std::string>;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("flow_slurm_unit_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
  std::string read(const std::string& name) const {
    std::ifstream in(path / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
};

std::string error_of(const std::string& path) {
  try {
    load_slurm_options(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SlurmSubmit, ThreadsMemoryAndRuntimeBecomeSbatchOptions) {
  ExecJob job;
  job.name = "sim[b=K,r=0]";
  job.threads = 4;
  job.resources = {{"mem_mb", 3000}, {"runtime", 90}, {"gpus", 1}};
  SlurmRuleOptions rule;
  rule.partition = "long";
  rule.account = "geo";
  rule.mem_mb = 100;  // a default: the rule's own mem_mb wins
  rule.flags = {"--qos=normal"};
  EXPECT_EQ(sbatch_resource_options(job, rule),
            (Words{"--nodes=1", "--ntasks=1", "--cpus-per-task=4", "--mem=3000M", "--time=90", "--partition=long",
                   "--account=geo", "--qos=normal"}));
  job.resources.clear();
  EXPECT_EQ(sbatch_resource_options(job, {}), (Words{"--nodes=1", "--ntasks=1", "--cpus-per-task=4"}));
  EXPECT_EQ(rule_of_key("sim[b=K,r=0]"), "sim");
  EXPECT_EQ(rule_of_key("all"), "all");
}

TEST(SlurmOptionsFile, RuleSettingsOverlayTheDefaults) {
  TempDir t;
  auto path = t.write("slurm.json", R"({"default": {"partition": "short", "account": "geo", "flags": ["--qos=a"],
      "runtime": 60}, "rules": {"sim": {"partition": "long", "flags": ["--constraint=avx2"], "mem_mb": 2000}},
      "poll_s": 2, "array_min": 3})");
  SlurmOptions o = load_slurm_options(path);
  EXPECT_DOUBLE_EQ(o.poll_s, 2);
  EXPECT_EQ(o.array_min, 3u);
  SlurmRuleOptions sim = o.for_rule("sim");
  EXPECT_EQ(*sim.partition, "long");
  EXPECT_EQ(*sim.account, "geo");
  EXPECT_EQ(*sim.runtime_min, 60);
  EXPECT_EQ(*sim.mem_mb, 2000);
  EXPECT_EQ(sim.flags, (Words{"--qos=a", "--constraint=avx2"}));
  EXPECT_EQ(*o.for_rule("table").partition, "short");
  EXPECT_FALSE(o.for_rule("table").mem_mb);
}

TEST(SlurmOptionsFile, ErrorsNameTheFileTheKeyAndWhatWasExpected) {
  TempDir t;
  std::string p = (t.path / "s.json").string();
  t.write("s.json", R"({"rules": {"sim": {"partition": 3}}})");
  EXPECT_EQ(error_of(p), p + ": key rules.sim.partition: expected a non-empty string");
  t.write("s.json", R"({"default": {"runtime": "1h"}})");
  EXPECT_EQ(error_of(p), p + ": key default.runtime: expected a positive integer (minutes)");
  t.write("s.json", R"({"default": {"flags": ["qos=a"]}})");
  EXPECT_EQ(error_of(p), p + ": key default.flags[0]: expected an sbatch option starting with '-'");
  t.write("s.json", R"({"defaults": {}})");
  EXPECT_NE(error_of(p).find(p + ": key defaults: expected one of"), std::string::npos) << error_of(p);
  t.write("s.json", R"({"poll_s": 0.01})");
  EXPECT_NE(error_of(p).find("key poll_s: expected a number of seconds >= 0.2"), std::string::npos);
  t.write("s.json", "{\"default\": ");
  EXPECT_NE(error_of(p).find(p + ": not valid JSON"), std::string::npos);
  EXPECT_NE(error_of((t.path / "missing.json").string()).find("cannot read"), std::string::npos);
}

TEST(SlurmBatchScript, RunsTheChosenTaskWithStrictBashAndWritesItsStatus) {
  TempDir t;
  ExecJob a, b;
  a.name = "sim[b=K]";
  a.command = "echo \"it's $OMP_NUM_THREADS\" > a.txt";
  a.log_path = (t.path / "a.log").string();
  a.threads = 3;
  b.name = "sim[b=D]";
  b.command = "echo to-log; undefined_variable_is=$nope; echo never";  // -u must stop it
  b.log_path = (t.path / "b.log").string();
  std::string script = t.write("job.sh", batch_script({{&a, (t.path / "0.status").string()},
                                                       {&b, (t.path / "1.status").string()}}));
  std::string run = "cd '" + t.path.string() + "' && SLURMD_NODENAME=nodeX SLURM_ARRAY_TASK_ID=";
  EXPECT_EQ(std::system((run + "0 bash " + script).c_str()), 0);
  EXPECT_EQ(t.read("a.txt"), "it's 3\n");
  auto s0 = parse_task_status(t.read("0.status"));
  ASSERT_TRUE(s0);
  EXPECT_EQ(s0->exit_status, 0);
  EXPECT_EQ(s0->node, "nodeX");
  EXPECT_GE(s0->elapsed_s, 0);

  int rc = std::system((run + "1 bash " + script).c_str());
  EXPECT_NE(rc, 0);
  auto s1 = parse_task_status(t.read("1.status"));
  ASSERT_TRUE(s1);
  EXPECT_EQ(s1->exit_status, 1);
  EXPECT_NE(t.read("b.log").find("to-log"), std::string::npos);
  EXPECT_NE(t.read("b.log").find("nope: unbound variable"), std::string::npos) << t.read("b.log");
  EXPECT_EQ(t.read("b.log").find("never"), std::string::npos);
  EXPECT_NE(std::system((run + "7 bash " + script + " 2>/dev/null").c_str()), 0) << "no such task";
}

}  // namespace
}  // namespace flow
