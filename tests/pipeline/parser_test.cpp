// The workflow syntax and its error messages (file:line:column plus what was expected).
#include <gtest/gtest.h>

#include "flow/ast.h"

namespace flow {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_workflow(text, "wf");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(FlowParser, ParsesRulesWithBlocksNamesAndTemp) {
  WorkflowAst ast = parse_workflow(R"(configfile: "c.json"
# a comment
rule all:
    input:
        "a.txt",
        b = "b.txt"

rule make:
    output: temp("x/{n}.tmp"), keep = "x/{n}.txt"
    params:
        seed = 3,
        opts = {"k": [1, 2.5, True, None]}
    threads: 4
    resources: mem_mb = 100
    shell:
        "step one "
        "step two"
)",
                                   "wf");
  ASSERT_EQ(ast.rules.size(), 2u);
  EXPECT_EQ(ast.configfiles.size(), 1u);
  EXPECT_EQ(ast.rules[0].input.size(), 2u);
  EXPECT_EQ(ast.rules[0].input[1].name, "b");
  const RuleAst& make = ast.rules[1];
  ASSERT_EQ(make.output.size(), 2u);
  EXPECT_TRUE(make.output[0].temp);
  EXPECT_FALSE(make.output[1].temp);
  EXPECT_EQ(make.params.size(), 2u);
  EXPECT_EQ(make.shell, "step one step two") << "adjacent strings concatenate across lines";
  EXPECT_EQ(make.loc.line, 8);
}

TEST(FlowParser, TripleQuotedShellIsDedented) {
  WorkflowAst ast = parse_workflow("rule a:\n    output: \"o\"\n    shell:\n        \"\"\"\n        one\n          two\n        \"\"\"\n", "wf");
  EXPECT_EQ(ast.rules[0].shell, "one\n  two");
}

TEST(FlowParser, ErrorsSayWhereAndWhatWasExpected) {
  EXPECT_EQ(error_of("rule a:\n    outptu: \"x\"\n").substr(0, 6), "wf:2:5");
  EXPECT_NE(error_of("rule a:\n    outptu: \"x\"\n").find("unknown directive 'outptu'"), std::string::npos);
  EXPECT_NE(error_of("rule a\n    output: \"x\"\n").find("wf:2:5: expected ':' after the rule name, found name 'output'"), std::string::npos)
      << error_of("rule a\n    output: \"x\"\n");
  EXPECT_NE(error_of("rule a:\n    output: \"x\n").find("wf:2:13: unterminated string"), std::string::npos)
      << error_of("rule a:\n    output: \"x\n");
  EXPECT_NE(error_of("rule a:\n    output: \"x\" \"y\" ,, \n").find("expected a value"), std::string::npos);
  EXPECT_NE(error_of("rule a:\n    run:\n        print(1)\n").find("`run:` is not supported"), std::string::npos);
  EXPECT_NE(error_of("rule a:\n    output: \"x\"\n  shell: \"y\"\n").find("inconsistent indentation"), std::string::npos);
  EXPECT_NE(error_of("rule a:\n    output: \"x\"\nrule a:\n    output: \"y\"\n").find("defined twice"), std::string::npos);
  EXPECT_NE(error_of("rule a:\n    params: \"x\"\n").find("expected `name = value`"), std::string::npos);
  EXPECT_NE(error_of("rule a:\n    input: temp(\"x\")\n").find("temp() marks outputs only"), std::string::npos);
  EXPECT_NE(error_of("rule a:\n    output: [\"x\", \"y\"\n").find("expected ',' or ']'"), std::string::npos);
  EXPECT_NE(error_of("   rule a:\n").find("wf:1:4: expected a top-level statement at column 1"), std::string::npos);
}

}  // namespace
}  // namespace flow
