#pragma once
// Every user-facing failure is a flow::Error whose message already names the place (file:line:col,
// rule, job or path) and what was expected, so the CLI only has to print it.
#include <stdexcept>
#include <string>

namespace flow {

struct Location {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;
};

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail_at(const Location& where, const std::string& message);

}  // namespace flow
