#pragma once
// Evaluates workflow expressions to JSON values. A string literal is a pattern: inside a job it is
// formatted with the job's wildcards (so config["materials"]["{ballast}"] picks one material),
// outside a job it stays as written.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "flow/ast.h"
#include "flow/pattern.h"

namespace flow {

struct EvalContext {
  const nlohmann::json* config = nullptr;
  const std::map<std::string, nlohmann::json>* variables = nullptr;
  const Wildcards* wildcards = nullptr;  // null outside a job
  bool format_strings = false;           // format string literals with `wildcards`
};

nlohmann::json evaluate(const Expr& expr, const EvalContext& ctx);

// The text a value takes inside a path or a command: strings as they are, other values as JSON.
std::string value_text(const nlohmann::json& value);

}  // namespace flow
