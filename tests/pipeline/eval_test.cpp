// expand(), range(), config lookups with wildcards and shell rendering. Expected lists follow
// Snakemake's expand() (itertools.product order, first argument slowest).
#include <gtest/gtest.h>

#include "flow/job.h"
#include "flow/workflow.h"
#include "memory_disk.h"

namespace flow {
namespace {

using nlohmann::json;

Workflow load(testing::MemoryDisk& disk, const std::string& text, ConfigOptions options = {}) {
  return load_workflow_source(disk, text, "Flowfile", options);
}

const char* kConfig = R"({"ballasts": ["Kieselkalk", "Diabas"], "repeat_ids": [0, 1, 2],
  "materials": {"Kieselkalk": {"E": 3.0e10, "mu": 0.7}, "Diabas": {"E": 6.0e10, "mu": 0.6}}})";

TEST(FlowEval, ExpandIsACartesianProductFirstArgumentSlowest) {
  testing::MemoryDisk disk;
  Workflow wf = load(disk, "X = expand(\"{a}-{b}\", a=[\"1\", \"2\"], b=[\"x\", \"y\"])\n"
                           "rule all:\n    input: X\n");
  EXPECT_EQ(wf.variables.at("X"), json({"1-x", "1-y", "2-x", "2-y"}));
}

TEST(FlowEval, ExpandOverConfigListsAndRange) {
  testing::MemoryDisk disk;
  disk.write("c.json", kConfig);
  Workflow wf = load(disk, "configfile: \"c.json\"\n"
                           "A = expand(\"r/{ballast}/rep{rep}.h5\", ballast=config[\"ballasts\"], rep=range(2))\n"
                           "B = expand(\"s{rep}\", rep=config[\"repeat_ids\"]) + [\"extra\"]\n"
                           "rule all:\n    input: A, B\n");
  EXPECT_EQ(wf.variables.at("A"), json({"r/Kieselkalk/rep0.h5", "r/Kieselkalk/rep1.h5", "r/Diabas/rep0.h5",
                                        "r/Diabas/rep1.h5"}));
  EXPECT_EQ(wf.variables.at("B"), json({"s0", "s1", "s2", "extra"}));
}

TEST(FlowEval, ConfigLookupByWildcardPicksTheRelevantPart) {
  testing::MemoryDisk disk;
  disk.write("c.json", kConfig);
  Workflow wf = load(disk,
                     "configfile: \"c.json\"\n"
                     "rule sim:\n"
                     "    output: \"r/{ballast}/rep{rep}.h5\"\n"
                     "    params:\n"
                     "        material = config[\"materials\"][\"{ballast}\"],\n"
                     "        seed = wildcards.rep,\n"
                     "        label = \"{ballast}-{rep}\"\n"
                     "    shell: \"sim --material {params.material} --seed {params.seed} -o {output:q} {params.label}\"\n");
  JobInstance job = instantiate(wf, 0, {{"ballast", "Diabas"}, {"rep", "1"}});
  EXPECT_EQ(job.key, "sim[ballast=Diabas,rep=1]");
  EXPECT_EQ(job.params["material"], json::parse(R"({"E": 6.0e10, "mu": 0.6})"));
  // Canonical: sorted keys, shortest round-trip numbers, no spaces.
  EXPECT_EQ(job.params_json, R"({"label":"Diabas-1","material":{"E":60000000000.0,"mu":0.6},"seed":"1"})");
  EXPECT_EQ(render_command(wf, job, job.outputs, 1),
            R"(sim --material '{"E":60000000000.0,"mu":0.6}' --seed 1 -o r/Diabas/rep1.h5 Diabas-1)");
}

TEST(FlowEval, OverridesReachParams) {
  testing::MemoryDisk disk;
  disk.write("c.json", kConfig);
  Workflow wf = load(disk,
                     "configfile: \"c.json\"\n"
                     "rule sim:\n    output: \"{ballast}.h5\"\n"
                     "    params: m = config[\"materials\"][\"{ballast}\"], profile = config[\"profile\"]\n"
                     "    shell: \"x\"\n",
                     ConfigOptions{{}, {"materials.Kieselkalk.E=2.8e10", "profile=quick"}});
  JobInstance job = instantiate(wf, 0, {{"ballast", "Kieselkalk"}});
  EXPECT_DOUBLE_EQ(job.params["m"]["E"].get<double>(), 2.8e10);
  EXPECT_EQ(job.params["profile"], "quick");
}

TEST(FlowEval, MissingConfigKeyNamesThePlaceAndTheKeys) {
  testing::MemoryDisk disk;
  disk.write("c.json", kConfig);
  Workflow wf = load(disk, "configfile: \"c.json\"\n"
                           "rule sim:\n    output: \"{ballast}.h5\"\n"
                           "    params: m = config[\"materials\"][\"{ballast}\"]\n    shell: \"x\"\n");
  try {
    instantiate(wf, 0, {{"ballast", "Granit"}});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("Flowfile:4:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("has no key \"Granit\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("Diabas, Kieselkalk"), std::string::npos) << msg;
  }
}

TEST(FlowEval, InputWildcardMissingFromOutputIsAnError) {
  testing::MemoryDisk disk;
  Workflow wf = load(disk, "rule a:\n    input: \"{other}.txt\"\n    output: \"{x}.out\"\n    shell: \"x\"\n");
  EXPECT_THROW(instantiate(wf, 0, {{"x", "1"}}), Error);
}

}  // namespace
}  // namespace flow
