#include "flow/pattern.h"

#include <algorithm>
#include <cctype>

namespace flow {

const std::string* find_wildcard(const Wildcards& wildcards, std::string_view name) {
  for (const auto& [key, value] : wildcards)
    if (key == name) return &value;
  return nullptr;
}

static bool valid_name(std::string_view name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

static std::shared_ptr<const std::regex> compile(const std::string& source, const Location& where,
                                                 const std::string& name) {
  try {
    return std::make_shared<const std::regex>(source, std::regex::ECMAScript | std::regex::optimize);
  } catch (const std::regex_error& e) {
    fail_at(where, "invalid constraint regex for wildcard {" + name + "}: \"" + source + "\" (" +
                       e.what() + ")");
  }
}

Pattern Pattern::parse(std::string_view text, const Location& where) {
  Pattern p;
  p.source_ = std::string(text);
  std::string literal;
  auto flush = [&] {
    if (literal.empty()) return;
    p.parts_.push_back(Part{false, literal, {}, nullptr});
    literal.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '{' && i + 1 < text.size() && text[i + 1] == '{') {
      literal += '{';
      ++i;
    } else if (c == '}' && i + 1 < text.size() && text[i + 1] == '}') {
      literal += '}';
      ++i;
    } else if (c == '{') {
      // Braces inside a constraint ("[0-9]{2}") nest, so scan to the matching close.
      int depth = 1;
      std::size_t j = i + 1;
      for (; j < text.size() && depth > 0; ++j) {
        if (text[j] == '{') ++depth;
        if (text[j] == '}') --depth;
      }
      if (depth != 0)
        fail_at(where, "unclosed '{' in pattern \"" + std::string(text) +
                           "\" (write '{{' for a literal brace)");
      std::string_view body = text.substr(i + 1, j - i - 2);
      std::string name(body.substr(0, body.find(',')));
      name.erase(std::remove(name.begin(), name.end(), ' '), name.end());
      if (!valid_name(name))
        fail_at(where, "expected a wildcard name (letters, digits, '_') inside {} in \"" +
                           std::string(text) + "\", found \"{" + std::string(body) + "}\"");
      flush();
      Part part{true, name, {}, nullptr};
      if (auto comma = body.find(','); comma != std::string_view::npos) {
        part.constraint = std::string(body.substr(comma + 1));
        part.regex = compile(part.constraint, where, name);
      }
      p.parts_.push_back(std::move(part));
      i = j - 1;
    } else if (c == '}') {
      fail_at(where, "unmatched '}' in pattern \"" + std::string(text) +
                         "\" (write '}}' for a literal brace)");
    } else {
      literal += c;
    }
  }
  flush();
  if (!p.parts_.empty() && !p.parts_.front().wildcard) p.prefix_ = p.parts_.front().text;
  if (p.parts_.size() > 1 && !p.parts_.back().wildcard) p.suffix_ = p.parts_.back().text;
  return p;
}

bool Pattern::has_wildcards() const {
  return std::any_of(parts_.begin(), parts_.end(), [](const Part& p) { return p.wildcard; });
}

std::vector<std::string> Pattern::wildcard_names() const {
  std::vector<std::string> names;
  for (const auto& part : parts_)
    if (part.wildcard && std::find(names.begin(), names.end(), part.text) == names.end())
      names.push_back(part.text);
  return names;
}

void Pattern::constrain(const std::map<std::string, std::string>& constraints, const Location& where) {
  for (auto& part : parts_) {
    if (!part.wildcard || part.regex) continue;
    if (auto it = constraints.find(part.text); it != constraints.end()) {
      part.constraint = it->second;
      part.regex = compile(part.constraint, where, part.text);
    }
  }
}

std::string Pattern::format(const Wildcards& values, const std::string& what) const {
  std::string out;
  for (const auto& part : parts_) {
    if (!part.wildcard) {
      out += part.text;
      continue;
    }
    const std::string* value = find_wildcard(values, part.text);
    if (!value) {
      std::string known;
      for (const auto& [name, v] : values) known += (known.empty() ? "" : ", ") + name;
      throw Error(what + " \"" + source_ + "\" uses wildcard {" + part.text +
                  "}, which its rule's output does not define (it defines: " +
                  (known.empty() ? "none" : known) + ")");
    }
    out += *value;
  }
  return out;
}

std::string Pattern::format_partial(const std::map<std::string, std::string>& values) const {
  std::string out;
  for (const auto& part : parts_) {
    if (!part.wildcard) {
      out += part.text;
    } else if (auto it = values.find(part.text); it != values.end()) {
      out += it->second;
    } else {
      out += "{" + part.text + (part.constraint.empty() ? "" : "," + part.constraint) + "}";
    }
  }
  return out;
}

bool Pattern::match(std::string_view path, Wildcards& out) const {
  if (path.size() < prefix_.size() + suffix_.size()) return false;
  if (path.compare(0, prefix_.size(), prefix_) != 0) return false;
  if (path.compare(path.size() - suffix_.size(), suffix_.size(), suffix_) != 0) return false;
  out.clear();
  return match_from(path, 0, 0, out);
}

bool Pattern::match_from(std::string_view path, std::size_t index, std::size_t pos,
                         Wildcards& out) const {
  if (index == parts_.size()) return pos == path.size();
  const Part& part = parts_[index];
  if (!part.wildcard) {
    if (path.compare(pos, part.text.size(), part.text) != 0) return false;
    return match_from(path, index + 1, pos + part.text.size(), out);
  }
  if (const std::string* bound = find_wildcard(out, part.text)) {
    if (path.compare(pos, bound->size(), *bound) != 0) return false;
    return match_from(path, index + 1, pos + bound->size(), out);
  }
  // Greedy, like the regex ".+": the longest candidate value first.
  for (std::size_t end = path.size(); end > pos; --end) {
    std::string_view value = path.substr(pos, end - pos);
    if (part.regex && !std::regex_match(value.begin(), value.end(), *part.regex)) continue;
    out.emplace_back(part.text, std::string(value));
    if (match_from(path, index + 1, end, out)) return true;
    out.pop_back();
  }
  return false;
}

}  // namespace flow
