#include "flow/eval.h"

#include <algorithm>

namespace flow {

using nlohmann::json;

std::string value_text(const json& value) {
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

namespace {

std::string type_name(const json& v) { return v.type_name(); }

std::string keys_of(const json& object) {
  std::string out;
  int n = 0;
  for (auto it = object.begin(); it != object.end() && n < 12; ++it, ++n)
    out += (out.empty() ? "" : ", ") + it.key();
  if (object.size() > 12) out += ", ...";
  return out.empty() ? "none" : out;
}

// "config[\"materials\"][\"Kieselkalk\"]" for error messages.
std::string describe_path(const Expr& e) {
  if (e.kind == Expr::Kind::Name) return e.text;
  if (e.kind == Expr::Kind::Subscript && e.items[1]->kind == Expr::Kind::String)
    return describe_path(*e.items[0]) + "[\"" + e.items[1]->text + "\"]";
  if (e.kind == Expr::Kind::Subscript) return describe_path(*e.items[0]) + "[...]";
  if (e.kind == Expr::Kind::Attribute) return describe_path(*e.items[0]) + "." + e.text;
  return "value";
}

json as_list(const json& v) {
  if (v.is_array()) return v;
  return json::array({v});
}

json expand(const Expr& call, const EvalContext& ctx) {
  if (call.args.empty() || !call.args[0].name.empty())
    fail_at(call.loc, "expand() expects a pattern (or list of patterns) as its first argument");
  EvalContext raw = ctx;
  raw.format_strings = false;
  json patterns = as_list(evaluate(*call.args[0].value, raw));
  std::vector<std::pair<std::string, std::vector<std::string>>> dims;
  for (std::size_t i = 1; i < call.args.size(); ++i) {
    const Arg& arg = call.args[i];
    if (arg.name.empty()) fail_at(arg.value->loc, "expand() takes one pattern and then name=values arguments");
    json values = as_list(evaluate(*arg.value, ctx));
    std::vector<std::string> texts;
    for (const auto& v : values) {
      if (v.is_object() || v.is_array())
        fail_at(arg.value->loc, "expand(): values of '" + arg.name + "' must be strings or numbers, found " + type_name(v));
      texts.push_back(value_text(v));
    }
    dims.emplace_back(arg.name, std::move(texts));
  }
  json out = json::array();
  for (const auto& p : patterns) {
    if (!p.is_string()) fail_at(call.loc, "expand(): a pattern must be a string, found " + type_name(p));
    Pattern pattern = Pattern::parse(p.get<std::string>(), call.loc);
    // Cartesian product, the first argument varying slowest (itertools.product order).
    std::vector<std::size_t> index(dims.size(), 0);
    bool empty = std::any_of(dims.begin(), dims.end(), [](const auto& d) { return d.second.empty(); });
    while (!empty) {
      std::map<std::string, std::string> values;
      for (std::size_t d = 0; d < dims.size(); ++d) values[dims[d].first] = dims[d].second[index[d]];
      out.push_back(pattern.format_partial(values));
      std::size_t d = dims.size();
      while (d > 0 && ++index[d - 1] == dims[d - 1].second.size()) index[--d] = 0;
      if (d == 0) break;
    }
  }
  return out;
}

json range(const Expr& call, const EvalContext& ctx) {
  std::vector<long long> a;
  for (const auto& arg : call.args) {
    json v = evaluate(*arg.value, ctx);
    if (!arg.name.empty() || !v.is_number_integer())
      fail_at(arg.value->loc, "range() expects integer arguments, found " + type_name(v));
    a.push_back(v.get<long long>());
  }
  if (a.empty() || a.size() > 3) fail_at(call.loc, "range() expects 1 to 3 integer arguments");
  long long start = a.size() == 1 ? 0 : a[0];
  long long stop = a.size() == 1 ? a[0] : a[1];
  long long step = a.size() == 3 ? a[2] : 1;
  if (step == 0) fail_at(call.loc, "range() step must not be zero");
  json out = json::array();
  for (long long i = start; step > 0 ? i < stop : i > stop; i += step) out.push_back(i);
  return out;
}

json call(const Expr& e, const EvalContext& ctx) {
  if (e.text == "expand") return expand(e, ctx);
  if (e.text == "range") return range(e, ctx);
  if (e.text == "len") {
    if (e.args.size() != 1) fail_at(e.loc, "len() expects one argument");
    json v = evaluate(*e.args[0].value, ctx);
    if (!v.is_array() && !v.is_object() && !v.is_string())
      fail_at(e.loc, "len() expects a list, dictionary or string, found " + type_name(v));
    return v.is_string() ? v.get<std::string>().size() : v.size();
  }
  if (e.text == "temp") fail_at(e.loc, "temp() may only wrap a whole output item, e.g. `output: temp(\"x.txt\")`");
  fail_at(e.loc, "unknown function '" + e.text + "'; expected expand, range, len or temp");
}

json subscript(const Expr& e, const EvalContext& ctx) {
  json object = evaluate(*e.items[0], ctx);
  json key = evaluate(*e.items[1], ctx);
  if (object.is_object()) {
    if (!key.is_string())
      fail_at(e.items[1]->loc, "a dictionary key must be a string, found " + type_name(key));
    auto it = object.find(key.get<std::string>());
    if (it == object.end()) {
      std::string hint;
      if (key.get<std::string>().find('{') != std::string::npos && !ctx.wildcards)
        hint = " (wildcards are filled in only inside a rule whose output has them)";
      fail_at(e.items[1]->loc, describe_path(*e.items[0]) + " has no key \"" + key.get<std::string>() +
                                   "\"" + hint + "; its keys are: " + keys_of(object));
    }
    return *it;
  }
  if (object.is_array()) {
    if (!key.is_number_integer())
      fail_at(e.items[1]->loc, "a list index must be an integer, found " + type_name(key));
    long long i = key.get<long long>();
    long long n = static_cast<long long>(object.size());
    if (i < 0) i += n;
    if (i < 0 || i >= n)
      fail_at(e.items[1]->loc, describe_path(*e.items[0]) + " has " + std::to_string(n) +
                                   " elements; index " + key.dump() + " is out of range");
    return object[static_cast<std::size_t>(i)];
  }
  fail_at(e.loc, describe_path(*e.items[0]) + " is a " + type_name(object) + " and cannot be subscripted");
}

}  // namespace

json evaluate(const Expr& e, const EvalContext& ctx) {
  switch (e.kind) {
    case Expr::Kind::Literal: return e.literal;
    case Expr::Kind::String:
      if (ctx.format_strings && ctx.wildcards) {
        try {
          return Pattern::parse(e.text, e.loc).format(*ctx.wildcards, "string");
        } catch (const Error& err) {
          if (std::string(err.what()).rfind(e.loc.file, 0) == 0) throw;
          fail_at(e.loc, err.what());
        }
      }
      return e.text;
    case Expr::Kind::List: {
      json out = json::array();
      for (const auto& item : e.items) out.push_back(evaluate(*item, ctx));
      return out;
    }
    case Expr::Kind::Dict: {
      json out = json::object();
      for (const auto& arg : e.args) out[arg.name] = evaluate(*arg.value, ctx);
      return out;
    }
    case Expr::Kind::Name:
      if (e.text == "config") return *ctx.config;
      if (ctx.variables)
        if (auto it = ctx.variables->find(e.text); it != ctx.variables->end()) return it->second;
      if (e.text == "wildcards") fail_at(e.loc, "`wildcards` must be followed by .NAME");
      fail_at(e.loc, "unknown name '" + e.text + "'; expected config, wildcards.NAME or a variable defined above");
    case Expr::Kind::Attribute: {
      const Expr& object = *e.items[0];
      if (object.kind != Expr::Kind::Name || object.text != "wildcards")
        fail_at(e.loc, "attributes are only available on `wildcards` (wildcards.NAME); use [\"key\"] for config");
      if (!ctx.wildcards) fail_at(e.loc, "wildcards." + e.text + " is used outside a rule with wildcards");
      const std::string* value = find_wildcard(*ctx.wildcards, e.text);
      if (!value) fail_at(e.loc, "this rule's output has no wildcard {" + e.text + "}");
      return *value;
    }
    case Expr::Kind::Subscript: return subscript(e, ctx);
    case Expr::Kind::Call: return call(e, ctx);
    case Expr::Kind::Add: {
      json lhs = evaluate(*e.items[0], ctx);
      json rhs = evaluate(*e.items[1], ctx);
      if (lhs.is_string() && rhs.is_string()) return lhs.get<std::string>() + rhs.get<std::string>();
      if (lhs.is_array() && rhs.is_array()) {
        for (const auto& v : rhs) lhs.push_back(v);
        return lhs;
      }
      if (lhs.is_number() && rhs.is_number()) {
        if (lhs.is_number_integer() && rhs.is_number_integer()) return lhs.get<long long>() + rhs.get<long long>();
        return lhs.get<double>() + rhs.get<double>();
      }
      fail_at(e.loc, "cannot add a " + type_name(lhs) + " and a " + type_name(rhs));
    }
  }
  fail_at(e.loc, "internal error: unknown expression");
}

}  // namespace flow
