#pragma once
// A rule's shell command split into literal text and fields such as {input.sim}, {params.material},
// {wildcards.rep}, {output[0]:q}. Fields are checked against the rule when the workflow loads.
#include <string>
#include <vector>

#include "flow/error.h"

namespace flow {

struct ShellField {
  std::string root;    // input, output, log, params, wildcards, threads, resources
  std::string member;  // after '.', may be empty
  int index = -1;      // [N], or -1
  bool quote = false;  // ":q"
  std::string text;    // as written, for messages
};

struct ShellTemplate {
  std::vector<std::string> literals;  // literals.size() == fields.size() + 1
  std::vector<ShellField> fields;
  static ShellTemplate parse(const std::string& command, const Location& where);
};

std::string shell_quote(const std::string& text);

}  // namespace flow
