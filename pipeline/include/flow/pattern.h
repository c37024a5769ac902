#pragma once
// File patterns with named wildcards: "results/{ballast}/rep{rep,[0-9]+}.h5". "{{" and "}}" are
// literal braces. Unconstrained wildcards match ".+" greedily, as in Snakemake; a name that occurs
// twice must match the same text both times.
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flow/error.h"

namespace flow {

// Ordered as the wildcards first appear in the rule's first output.
using Wildcards = std::vector<std::pair<std::string, std::string>>;

const std::string* find_wildcard(const Wildcards& wildcards, std::string_view name);

class Pattern {
 public:
  struct Part {
    bool wildcard = false;
    std::string text;        // literal text, or the wildcard's name
    std::string constraint;  // regex source, empty for ".+"
    std::shared_ptr<const std::regex> regex;
  };

  static Pattern parse(std::string_view text, const Location& where);

  const std::string& source() const { return source_; }
  const std::vector<Part>& parts() const { return parts_; }
  bool has_wildcards() const;
  std::vector<std::string> wildcard_names() const;

  // Gives each unconstrained wildcard the regex from `constraints` (rule or workflow level).
  void constrain(const std::map<std::string, std::string>& constraints, const Location& where);

  // Throws if a wildcard has no value; `what` names the thing being formatted for the message.
  std::string format(const Wildcards& values, const std::string& what) const;
  // Substitutes the given names only; other wildcards stay as "{name}" and literal braces become
  // single braces, so "{{x}}" survives one expansion as a wildcard (Snakemake's expand()).
  std::string format_partial(const std::map<std::string, std::string>& values) const;

  bool match(std::string_view path, Wildcards& out) const;

 private:
  bool match_from(std::string_view path, std::size_t part, std::size_t pos, Wildcards& out) const;
  std::string source_;
  std::vector<Part> parts_;
  std::string prefix_, suffix_;  // literal ends, for a cheap first rejection
};

}  // namespace flow
