#pragma once
// A workflow ready for graph building: the file parsed, config loaded and merged, top-level
// variables evaluated, and each rule's output patterns and shell template compiled.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "flow/ast.h"
#include "flow/config.h"
#include "flow/eval.h"
#include "flow/disk.h"
#include "flow/pattern.h"
#include "flow/shell_template.h"

namespace flow {

struct OutputSpec {
  std::string name;  // empty unless the item was named
  Pattern pattern;
  bool temp = false;
};

struct Rule {
  int index = 0;
  std::string name;
  std::vector<OutputSpec> outputs;
  std::vector<std::string> wildcards;  // in order of first appearance in the outputs
  // Per input/log/programs item: its pattern when the item is a plain string (the common case),
  // parsed once here instead of once per job.
  std::vector<std::optional<Pattern>> input_patterns, log_patterns, program_patterns;
  ShellTemplate shell;
};

struct Workflow {
  WorkflowAst ast;
  nlohmann::json config;
  std::map<std::string, nlohmann::json> variables;
  std::vector<Rule> rules;
  std::unordered_map<std::string, int> rule_index;
  std::set<std::pair<int, int>> preferred;  // (a, b): ruleorder prefers rule a over rule b
  int default_rule = 0;

  const RuleAst& ast_of(const Rule& rule) const { return ast.rules[static_cast<std::size_t>(rule.index)]; }
  EvalContext static_context() const;
};

Workflow load_workflow(Disk& disk, const std::string& path, const ConfigOptions& options);
// For tests and tools that hold the text already.
Workflow load_workflow_source(Disk& disk, const std::string& source, const std::string& path,
                              const ConfigOptions& options);

}  // namespace flow
