#pragma once
// Tokens of the Snakefile-like workflow language. Indentation matters only at the start of a line
// outside brackets, as in Python; `starts_line` marks those tokens for the parser.
#include <string>
#include <vector>

#include "flow/error.h"

namespace flow {

struct Token {
  enum class Kind { Name, String, Number, Op, End };
  Kind kind = Kind::End;
  std::string text;  // identifier, decoded string, number text, or the operator
  Location loc;
  bool starts_line = false;
  bool triple_quoted = false;
  bool is(Kind k, const char* t) const { return kind == k && text == t; }
  bool is_op(const char* op) const { return is(Kind::Op, op); }
  std::string describe() const;
};

std::vector<Token> tokenize(const std::string& source, const std::string& file);

}  // namespace flow
