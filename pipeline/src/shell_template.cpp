#include "flow/shell_template.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace flow {

std::string shell_quote(const std::string& text) {
  bool safe = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("_./=:,+-@%").find(c) != std::string_view::npos;
  });
  if (safe) return text;
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

ShellTemplate ShellTemplate::parse(const std::string& command, const Location& where) {
  static const std::set<std::string> kRoots = {"input", "output", "log", "params", "wildcards", "threads", "resources"};
  ShellTemplate t;
  t.literals.emplace_back();
  for (std::size_t i = 0; i < command.size(); ++i) {
    char c = command[i];
    if ((c == '{' || c == '}') && i + 1 < command.size() && command[i + 1] == c) {
      t.literals.back() += c;
      ++i;
      continue;
    }
    if (c == '}') fail_at(where, "unmatched '}' in the shell command (write '}}' for a literal brace)");
    if (c != '{') {
      t.literals.back() += c;
      continue;
    }
    std::size_t close = command.find('}', i);
    if (close == std::string::npos) fail_at(where, "unclosed '{' in the shell command (write '{{' for a literal brace)");
    ShellField f;
    f.text = command.substr(i, close - i + 1);
    std::string body = command.substr(i + 1, close - i - 1);
    if (auto colon = body.find(':'); colon != std::string::npos) {
      if (body.substr(colon + 1) != "q")
        fail_at(where, "unknown format '" + body.substr(colon + 1) + "' in " + f.text + "; the only one is :q (shell-quote)");
      f.quote = true;
      body = body.substr(0, colon);
    }
    if (auto bracket = body.find('['); bracket != std::string::npos) {
      if (body.back() != ']') fail_at(where, "expected ']' in " + f.text);
      try {
        f.index = std::stoi(body.substr(bracket + 1, body.size() - bracket - 2));
      } catch (const std::exception&) {
        fail_at(where, "expected an integer index in " + f.text);
      }
      body = body.substr(0, bracket);
    }
    auto dot = body.find('.');
    f.root = body.substr(0, dot);
    if (dot != std::string::npos) f.member = body.substr(dot + 1);
    if (!kRoots.count(f.root))
      fail_at(where, "unknown field " + f.text + " in the shell command; expected {input}, {output}, {log}, "
                     "{params.NAME}, {wildcards.NAME}, {threads} or {resources.NAME}");
    t.fields.push_back(std::move(f));
    t.literals.emplace_back();
    i = close;
  }
  return t;
}

}  // namespace flow
