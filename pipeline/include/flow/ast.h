#pragma once
// The parsed workflow file, before config is loaded: expressions stay trees because strings in
// rules are patterns that only become paths once a job's wildcards are known.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flow/error.h"

namespace flow {

struct Expr;
using ExprPtr = std::shared_ptr<const Expr>;

struct Arg {
  std::string name;  // empty for a positional argument
  ExprPtr value;
};

struct Expr {
  enum class Kind {
    Literal,    // number, True/False/None: `literal`
    String,     // `text`, a pattern when used in a rule
    List,       // `items`
    Dict,       // `args` (name = key)
    Name,       // `text`: config, wildcards, a top-level variable
    Subscript,  // items = {object, key}
    Attribute,  // items = {object}, `text` = attribute
    Call,       // `text` = function, `args`
    Add,        // items = {lhs, rhs}
  };
  Kind kind = Kind::Literal;
  Location loc;
  nlohmann::json literal;
  std::string text;
  std::vector<ExprPtr> items;
  std::vector<Arg> args;
};

// One entry of a directive: `"a.txt"`, `sim = "b.h5"` or `temp("c.h5")`.
struct Item {
  std::string name;
  ExprPtr value;
  bool temp = false;
  Location loc;
};

struct RuleAst {
  std::string name;
  Location loc;
  std::vector<Item> input, output, params, log, resources, programs, wildcard_constraints;
  ExprPtr threads;
  bool has_shell = false;
  std::string shell;
  Location shell_loc;
  bool default_target = false;
};

struct Assignment {
  std::string name;
  ExprPtr value;
  Location loc;
};

struct WorkflowAst {
  std::string path;
  std::vector<ExprPtr> configfiles;
  std::vector<Assignment> assignments;
  std::vector<Item> wildcard_constraints;
  std::vector<std::vector<std::string>> ruleorders;  // each: higher priority first
  Location ruleorder_loc;
  std::vector<RuleAst> rules;
};

WorkflowAst parse_workflow(const std::string& source, const std::string& path);

}  // namespace flow
