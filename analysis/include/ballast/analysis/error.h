#pragma once
// The one exception type of the analysis library: what() names the argument (or file and key)
// and what was expected, so a command-line program can print it as it is.
#include <stdexcept>

namespace ballast::analysis {

class AnalysisError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace ballast::analysis
