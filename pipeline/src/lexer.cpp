#include "flow/lexer.h"

#include <cctype>

namespace flow {

std::string Token::describe() const {
  switch (kind) {
    case Kind::Name: return "name '" + text + "'";
    case Kind::String: return "a string";
    case Kind::Number: return "number " + text;
    case Kind::Op: return "'" + text + "'";
    case Kind::End: return "the end of the file";
  }
  return "?";
}

namespace {

class Lexer {
 public:
  Lexer(const std::string& source, const std::string& file) : src_(source), file_(file) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    bool line_start = true;
    while (pos_ < src_.size()) {
      char c = src_[pos_];
      if (c == '\n') {
        advance();
        if (depth_ == 0) line_start = true;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') {
        advance();
        continue;
      }
      if (c == '#') {
        while (pos_ < src_.size() && src_[pos_] != '\n') advance();
        continue;
      }
      if (c == '\\' && pos_ + 1 < src_.size() && src_[pos_ + 1] == '\n') {
        advance();
        advance();
        continue;
      }
      Token token = next();
      token.starts_line = line_start && depth_ == 0;
      if (token.kind == Token::Kind::Op) {
        if (token.text == "(" || token.text == "[" || token.text == "{") ++depth_;
        if ((token.text == ")" || token.text == "]" || token.text == "}") && depth_ > 0) --depth_;
      }
      line_start = false;
      out.push_back(std::move(token));
    }
    Token end;
    end.loc = here();
    end.starts_line = true;
    out.push_back(end);
    return out;
  }

 private:
  Location here() const { return Location{file_, line_, col_}; }

  void advance() {
    if (src_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }

  Token next() {
    Token t;
    t.loc = here();
    char c = src_[pos_];
    bool raw = false;
    if ((c == 'r' || c == 'R') && pos_ + 1 < src_.size() && (src_[pos_ + 1] == '"' || src_[pos_ + 1] == '\'')) {
      raw = true;
      advance();
      c = src_[pos_];
    } else if ((c == 'f' || c == 'F') && pos_ + 1 < src_.size() &&
               (src_[pos_ + 1] == '"' || src_[pos_ + 1] == '\'')) {
      fail_at(t.loc, "f-strings are not supported; write wildcards as {name} inside a plain string");
    }
    if (c == '"' || c == '\'') return string(t, raw);
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      t.kind = Token::Kind::Name;
      while (pos_ < src_.size() && (std::isalnum(static_cast<unsigned char>(src_[pos_])) || src_[pos_] == '_')) {
        t.text += src_[pos_];
        advance();
      }
      return t;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '-' && pos_ + 1 < src_.size() && std::isdigit(static_cast<unsigned char>(src_[pos_ + 1])))) {
      t.kind = Token::Kind::Number;
      t.text += c;
      advance();
      while (pos_ < src_.size()) {
        char d = src_[pos_];
        bool exponent_sign = (d == '-' || d == '+') && (t.text.back() == 'e' || t.text.back() == 'E');
        if (!(std::isdigit(static_cast<unsigned char>(d)) || d == '.' || d == 'e' || d == 'E' || d == '_' ||
              exponent_sign))
          break;
        if (d != '_') t.text += d;
        advance();
      }
      return t;
    }
    static const std::string kOps = ":,=[](){}+.>*";
    if (kOps.find(c) != std::string::npos) {
      t.kind = Token::Kind::Op;
      t.text = c;
      advance();
      return t;
    }
    fail_at(t.loc, std::string("unexpected character '") + c + "'");
  }

  Token string(Token t, bool raw) {
    t.kind = Token::Kind::String;
    char quote = src_[pos_];
    bool triple = pos_ + 2 < src_.size() && src_[pos_ + 1] == quote && src_[pos_ + 2] == quote;
    t.triple_quoted = triple;
    for (int i = 0; i < (triple ? 3 : 1); ++i) advance();
    for (;;) {
      if (pos_ >= src_.size()) fail_at(t.loc, "unterminated string (expected a closing " + std::string(triple ? 3 : 1, quote) + ")");
      char c = src_[pos_];
      if (!triple && c == '\n') fail_at(t.loc, "unterminated string: a new line inside a single-quoted string (use \"\"\"...\"\"\" for several lines)");
      if (c == quote && (!triple || (pos_ + 2 < src_.size() && src_[pos_ + 1] == quote && src_[pos_ + 2] == quote))) {
        for (int i = 0; i < (triple ? 3 : 1); ++i) advance();
        return t;
      }
      if (c == '\\' && pos_ + 1 < src_.size()) {
        char e = src_[pos_ + 1];
        if (raw) {
          t.text += c;
          t.text += e;
        } else if (e == 'n') {
          t.text += '\n';
        } else if (e == 't') {
          t.text += '\t';
        } else if (e == '\n') {
          // A backslash-newline continues the line, as in Python.
        } else if (e == '\\' || e == '"' || e == '\'') {
          t.text += e;
        } else {
          t.text += c;
          t.text += e;
        }
        advance();
        advance();
        continue;
      }
      t.text += c;
      advance();
    }
  }

  const std::string& src_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1, col_ = 1;
  int depth_ = 0;
};

}  // namespace

std::vector<Token> tokenize(const std::string& source, const std::string& file) {
  return Lexer(source, file).run();
}

}  // namespace flow
