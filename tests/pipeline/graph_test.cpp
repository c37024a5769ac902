// DAG building: resolution by output patterns, topological order, and the three structural errors
// (missing input, ambiguous producer, cycle), each naming the rules and files involved.
#include <gtest/gtest.h>

#include <algorithm>

#include "flow/graph.h"
#include "memory_disk.h"

namespace flow {
namespace {

Graph build(testing::MemoryDisk& disk, const std::string& text, std::vector<std::string> targets = {}) {
  Workflow wf = load_workflow_source(disk, text, "wf", {});
  return build_graph(wf, GraphOptions{std::move(targets)}, disk);
}

std::string error_of(testing::MemoryDisk& disk, const std::string& text) {
  try {
    build(disk, text);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

const char* kChain = R"(
rule all:
    input: expand("out/{s}.b", s=["1", "2"])
rule b:
    input: "out/{s}.a"
    output: "out/{s}.b"
    shell: "cp {input} {output}"
rule a:
    input: "src/{s}.txt"
    output: "out/{s}.a"
    shell: "bin/tool {input} > {output}"
)";

TEST(FlowGraph, ResolvesBackwardsInTopologicalOrder) {
  testing::MemoryDisk disk;
  disk.write("src/1.txt", "one");
  disk.write("src/2.txt", "two");
  disk.write("bin/tool", "#!", true);
  Graph g = build(disk, kChain);
  ASSERT_EQ(g.jobs.size(), 5u);  // all, 2 x b, 2 x a
  for (JobId j = 0; j < g.jobs.size(); ++j)
    for (JobId d : g.jobs[j].deps) EXPECT_LT(d, j) << "deps come first";
  EXPECT_EQ(g.jobs.back().spec.key, "all");
  auto a1 = std::find_if(g.jobs.begin(), g.jobs.end(), [](const GraphJob& j) { return j.spec.key == "a[s=1]"; });
  ASSERT_NE(a1, g.jobs.end());
  ASSERT_EQ(a1->programs.size(), 1u) << "an executable path in the command is a program";
  EXPECT_EQ(g.paths[a1->programs[0]], "bin/tool");
  EXPECT_EQ(a1->command, "bin/tool src/1.txt > out/1.a");
}

TEST(FlowGraph, TargetsCanBeFilesOrRules) {
  testing::MemoryDisk disk;
  disk.write("src/1.txt", "one");
  Graph g = build(disk, kChain, {"out/1.a"});
  ASSERT_EQ(g.jobs.size(), 1u);
  EXPECT_EQ(g.jobs[0].spec.key, "a[s=1]");
  EXPECT_THROW(build(disk, kChain, {"b"}), Error) << "rule with wildcards is not a target";
  EXPECT_THROW(build(disk, kChain, {"nothing/here"}), Error);
}

TEST(FlowGraph, MissingInputNamesFileAndJob) {
  testing::MemoryDisk disk;
  disk.write("src/1.txt", "one");
  std::string msg = error_of(disk, kChain);
  EXPECT_NE(msg.find("missing input src/2.txt of job a[s=2]"), std::string::npos) << msg;
}

const char* kAmbiguous = R"(
rule all:
    input: "x.out"
rule one:
    output: "{n}.out"
    shell: "echo 1 > {output}"
rule two:
    output: "{n}.out"
    shell: "echo 2 > {output}"
)";

TEST(FlowGraph, AmbiguousProducerNamesBothRules) {
  testing::MemoryDisk disk;
  std::string msg = error_of(disk, kAmbiguous);
  EXPECT_NE(msg.find("ambiguous: rules one, two can all produce x.out"), std::string::npos) << msg;
}

TEST(FlowGraph, RuleorderResolvesAmbiguity) {
  testing::MemoryDisk disk;
  Graph g = build(disk, std::string(kAmbiguous) + "ruleorder: two > one\n");
  ASSERT_EQ(g.jobs.size(), 2u);
  EXPECT_EQ(g.jobs[0].spec.key, "two[n=x]");
}

TEST(FlowGraph, CycleNamesTheJobs) {
  testing::MemoryDisk disk;
  std::string msg = error_of(disk, R"(
rule all:
    input: "1.a"
rule a:
    input: "{x}.b"
    output: "{x}.a"
    shell: "cp {input} {output}"
rule b:
    input: "{x}.a"
    output: "{x}.b"
    shell: "cp {input} {output}"
)");
  EXPECT_NE(msg.find("cycle in the workflow: a[x=1] -> b[x=1] -> a[x=1]"), std::string::npos) << msg;
}

TEST(FlowGraph, ConstraintsSteerResolution) {
  testing::MemoryDisk disk;
  Graph g = build(disk, R"(
wildcard_constraints:
    rep = "[0-9]+"
rule all:
    input: "r/rep3.txt", "r/repX.txt"
rule num:
    output: "r/rep{rep}.txt"
    shell: "echo n > {output}"
rule other:
    output: "r/{name}.txt"
    wildcard_constraints: name = "[a-zA-Z]+"
    shell: "echo o > {output}"
)");
  ASSERT_EQ(g.jobs.size(), 3u);
  EXPECT_EQ(g.jobs[0].spec.key, "num[rep=3]");
  EXPECT_EQ(g.jobs[1].spec.key, "other[name=repX]");
}

}  // namespace
}  // namespace flow
