#include <algorithm>
#include <set>

#include "flow/ast.h"
#include "flow/lexer.h"

namespace flow {

namespace {

// Shell commands in triple quotes are indented with the file; strip the common indentation and the
// blank first/last lines so the recorded command is the same wherever the rule sits.
std::string dedent(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r')) line.pop_back();
    lines.push_back(line);
    start = end + 1;
  }
  while (!lines.empty() && lines.front().empty()) lines.erase(lines.begin());
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  std::size_t indent = std::string::npos;
  for (const auto& line : lines)
    if (!line.empty()) indent = std::min(indent, line.find_first_not_of(" \t"));
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i) out += '\n';
    if (lines[i].size() >= indent && indent != std::string::npos) out += lines[i].substr(indent);
  }
  return out;
}

const std::set<std::string> kDirectives = {"input",   "output",    "params", "log",
                                           "threads", "resources", "shell",  "programs",
                                           "wildcard_constraints", "default_target"};

class Parser {
 public:
  Parser(std::vector<Token> tokens, std::string path) : toks_(std::move(tokens)) { ast_.path = std::move(path); }

  WorkflowAst run() {
    while (peek().kind != Token::Kind::End) statement();
    if (ast_.rules.empty()) fail_at(peek().loc, "expected at least one `rule NAME:` in the workflow");
    return std::move(ast_);
  }

 private:
  const Token& peek(std::size_t ahead = 0) const { return toks_[std::min(pos_ + ahead, toks_.size() - 1)]; }
  const Token& take() { return toks_[std::min(pos_++, toks_.size() - 1)]; }

  [[noreturn]] void expected(const std::string& what) {
    fail_at(peek().loc, "expected " + what + ", found " + peek().describe());
  }

  void expect_op(const char* op, const std::string& context) {
    if (!peek().is_op(op)) expected(std::string("'") + op + "' " + context);
    take();
  }

  std::string expect_name(const std::string& what) {
    if (peek().kind != Token::Kind::Name) expected(what);
    return take().text;
  }

  // A directive's value ends at the next line that is not indented deeper than the directive.
  bool at_block_end() const {
    const Token& t = peek();
    return t.kind == Token::Kind::End || (t.starts_line && t.loc.column <= block_col_);
  }

  void statement() {
    const Token& t = peek();
    if (!t.starts_line || t.loc.column != 1) expected("a top-level statement at column 1");
    block_col_ = 1;
    if (t.kind != Token::Kind::Name)
      expected("`rule NAME:`, `configfile:`, `wildcard_constraints:`, `ruleorder:` or `NAME = value`");
    if (t.text == "rule") return rule();
    if (t.text == "configfile") {
      take();
      expect_op(":", "after configfile");
      ast_.configfiles.push_back(expr());
      return end_of_statement();
    }
    if (t.text == "wildcard_constraints") {
      take();
      expect_op(":", "after wildcard_constraints");
      ast_.wildcard_constraints = items("wildcard_constraints", true);
      return;
    }
    if (t.text == "ruleorder") {
      ast_.ruleorder_loc = take().loc;
      expect_op(":", "after ruleorder");
      std::vector<std::string> order{expect_name("a rule name")};
      while (peek().is_op(">")) {
        take();
        order.push_back(expect_name("a rule name after '>'"));
      }
      ast_.ruleorders.push_back(std::move(order));
      return end_of_statement();
    }
    if (peek(1).is_op("=")) {
      Assignment a{take().text, nullptr, t.loc};
      take();
      a.value = expr();
      ast_.assignments.push_back(std::move(a));
      return end_of_statement();
    }
    expected("`rule NAME:`, `configfile:`, `wildcard_constraints:`, `ruleorder:` or `NAME = value`");
  }

  void end_of_statement() {
    if (!at_block_end()) expected("the end of the statement (a new line)");
  }

  void rule() {
    RuleAst rule;
    rule.loc = take().loc;
    rule.name = expect_name("a rule name after `rule`");
    for (const auto& other : ast_.rules)
      if (other.name == rule.name)
        fail_at(rule.loc, "rule '" + rule.name + "' is defined twice (first at " + other.loc.str() + ")");
    expect_op(":", "after the rule name");
    int body_col = 0;
    std::set<std::string> seen;
    while (peek().starts_line && peek().kind != Token::Kind::End && peek().loc.column > 1) {
      const Token& d = peek();
      if (body_col == 0) body_col = d.loc.column;
      if (d.loc.column != body_col)
        fail_at(d.loc, "inconsistent indentation in rule '" + rule.name + "': expected column " +
                           std::to_string(body_col));
      if (d.kind != Token::Kind::Name) expected("a directive name (input, output, params, shell, ...)");
      if (d.text == "run" || d.text == "script" || d.text == "notebook" || d.text == "wrapper")
        fail_at(d.loc, "`" + d.text + ":` is not supported; use `shell:` with the program's command line");
      if (!kDirectives.count(d.text))
        fail_at(d.loc, "unknown directive '" + d.text +
                           "'; expected one of input, output, params, log, threads, resources, shell, "
                           "programs, wildcard_constraints, default_target");
      if (!seen.insert(d.text).second) fail_at(d.loc, "directive '" + d.text + "' given twice in rule '" + rule.name + "'");
      std::string name = take().text;
      Location loc = d.loc;
      expect_op(":", "after `" + name + "`");
      block_col_ = body_col;
      directive(rule, name, loc);
    }
    if (seen.empty()) expected("an indented directive (input:, output:, shell:, ...) in rule '" + rule.name + "'");
    ast_.rules.push_back(std::move(rule));
  }

  void directive(RuleAst& rule, const std::string& name, const Location& loc) {
    if (name == "shell") {
      if (peek().kind != Token::Kind::String) expected("a string with the shell command");
      rule.shell_loc = peek().loc;
      ExprPtr e = strings();
      rule.shell = dedent(e->text);
      rule.has_shell = true;
      return end_of_directive();
    }
    if (name == "threads") {
      rule.threads = expr();
      return end_of_directive();
    }
    if (name == "default_target") {
      const Token& t = peek();
      if (t.kind != Token::Kind::Name || (t.text != "True" && t.text != "False"))
        expected("True or False after default_target:");
      rule.default_target = take().text == "True";
      return end_of_directive();
    }
    bool named_only = name == "params" || name == "resources" || name == "wildcard_constraints";
    std::vector<Item> list = items(name, named_only);
    if (name != "output")
      for (const auto& item : list)
        if (item.temp) fail_at(item.loc, "temp() marks outputs only; it cannot be used in `" + name + ":`");
    if (name == "input") rule.input = std::move(list);
    else if (name == "output") rule.output = std::move(list);
    else if (name == "params") rule.params = std::move(list);
    else if (name == "log") rule.log = std::move(list);
    else if (name == "resources") rule.resources = std::move(list);
    else if (name == "programs") rule.programs = std::move(list);
    else rule.wildcard_constraints = std::move(list);
    (void)loc;
  }

  void end_of_directive() {
    if (!at_block_end()) expected("a new line after the directive's value");
  }

  std::vector<Item> items(const std::string& directive, bool named_only) {
    std::vector<Item> out;
    if (at_block_end()) expected("a value for `" + directive + ":`");
    for (;;) {
      Item item;
      item.loc = peek().loc;
      if (peek().kind == Token::Kind::Name && peek(1).is_op("=")) {
        item.name = take().text;
        take();
      } else if (named_only) {
        expected("`name = value` in `" + directive + ":`");
      }
      if (peek().is(Token::Kind::Name, "temp") && peek(1).is_op("(")) {
        take();
        take();
        item.value = expr();
        expect_op(")", "to close temp(");
        item.temp = true;
      } else {
        item.value = expr();
      }
      for (const auto& other : out)
        if (!item.name.empty() && other.name == item.name)
          fail_at(item.loc, "name '" + item.name + "' given twice in `" + directive + ":`");
      out.push_back(std::move(item));
      if (peek().is_op(",")) {
        take();
        if (at_block_end()) break;
        continue;
      }
      if (at_block_end()) break;
      expected("',' between the values of `" + directive + ":` or a new line");
    }
    return out;
  }

  std::shared_ptr<Expr> make(Expr::Kind kind, const Location& loc) {
    auto e = std::make_shared<Expr>();
    e->kind = kind;
    e->loc = loc;
    return e;
  }

  ExprPtr expr() {
    ExprPtr lhs = postfix();
    while (peek().is_op("+") && !at_block_end()) {
      Location loc = take().loc;
      auto add = std::make_shared<Expr>();
      add->kind = Expr::Kind::Add;
      add->loc = loc;
      add->items = {lhs, postfix()};
      lhs = add;
    }
    return lhs;
  }

  ExprPtr postfix() {
    ExprPtr e = primary();
    for (;;) {
      if (peek().is_op("[") && !peek().starts_line) {
        auto sub = std::make_shared<Expr>();
        sub->kind = Expr::Kind::Subscript;
        sub->loc = take().loc;
        sub->items = {e, expr()};
        expect_op("]", "to close the subscript");
        e = sub;
      } else if (peek().is_op(".") && !peek().starts_line) {
        auto attr = std::make_shared<Expr>();
        attr->kind = Expr::Kind::Attribute;
        attr->loc = take().loc;
        attr->text = expect_name("an attribute name after '.'");
        attr->items = {e};
        e = attr;
      } else {
        return e;
      }
    }
  }

  // Adjacent string literals concatenate, also across lines, as in Python.
  ExprPtr strings() {
    auto e = std::make_shared<Expr>();
    e->kind = Expr::Kind::String;
    e->loc = peek().loc;
    e->text = take().text;
    while (peek().kind == Token::Kind::String && !at_block_end()) e->text += take().text;
    return e;
  }

  ExprPtr primary() {
    const Token& t = peek();
    if (at_block_end() && pos_ > 0) expected("a value");
    switch (t.kind) {
      case Token::Kind::String: return strings();
      case Token::Kind::Number: {
        auto e = make(Expr::Kind::Literal, t.loc);
        const std::string& s = take().text;
        try {
          bool is_float = s.find_first_of(".eE") != std::string::npos;
          e->literal = is_float ? nlohmann::json(std::stod(s)) : nlohmann::json(std::stoll(s));
        } catch (const std::exception&) {
          fail_at(t.loc, "invalid number '" + s + "'");
        }
        return e;
      }
      case Token::Kind::Name: {
        if (t.text == "True" || t.text == "False" || t.text == "None") {
          auto e = make(Expr::Kind::Literal, t.loc);
          e->literal = t.text == "None" ? nlohmann::json(nullptr) : nlohmann::json(t.text == "True");
          take();
          return e;
        }
        if (peek(1).is_op("(")) return call();
        auto e = make(Expr::Kind::Name, t.loc);
        e->text = take().text;
        return e;
      }
      case Token::Kind::Op:
        if (t.text == "[") return list();
        if (t.text == "{") return dict();
        if (t.text == "(") {
          take();
          ExprPtr inner = expr();
          expect_op(")", "to close '('");
          return inner;
        }
        break;
      case Token::Kind::End: break;
    }
    expected("a value (a string, number, list, config[...], expand(...) or range(...))");
  }

  ExprPtr call() {
    auto e = std::make_shared<Expr>();
    e->kind = Expr::Kind::Call;
    e->loc = peek().loc;
    e->text = take().text;
    take();  // (
    while (!peek().is_op(")")) {
      Arg arg;
      if (peek().kind == Token::Kind::Name && peek(1).is_op("=")) {
        arg.name = take().text;
        take();
      }
      arg.value = expr();
      e->args.push_back(std::move(arg));
      if (peek().is_op(",")) {
        take();
        continue;
      }
      if (!peek().is_op(")")) expected("',' or ')' in the arguments of " + e->text + "()");
    }
    take();
    return e;
  }

  ExprPtr list() {
    auto e = std::make_shared<Expr>();
    e->kind = Expr::Kind::List;
    e->loc = take().loc;
    while (!peek().is_op("]")) {
      e->items.push_back(expr());
      if (peek().is_op(",")) {
        take();
        continue;
      }
      if (!peek().is_op("]")) expected("',' or ']' in the list");
    }
    take();
    return e;
  }

  ExprPtr dict() {
    auto e = std::make_shared<Expr>();
    e->kind = Expr::Kind::Dict;
    e->loc = take().loc;
    while (!peek().is_op("}")) {
      if (peek().kind != Token::Kind::String) expected("a string key in the dictionary");
      Arg arg{take().text, nullptr};
      expect_op(":", "after the dictionary key");
      arg.value = expr();
      e->args.push_back(std::move(arg));
      if (peek().is_op(",")) {
        take();
        continue;
      }
      if (!peek().is_op("}")) expected("',' or '}' in the dictionary");
    }
    take();
    return e;
  }

  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  int block_col_ = 1;
  WorkflowAst ast_;
};

}  // namespace

WorkflowAst parse_workflow(const std::string& source, const std::string& path) {
  return Parser(tokenize(source, path), path).run();
}

}  // namespace flow
