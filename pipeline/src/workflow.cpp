#include "flow/workflow.h"

#include <algorithm>

#include "flow/eval.h"

namespace flow {

using nlohmann::json;

EvalContext Workflow::static_context() const {
  EvalContext ctx;
  ctx.config = &config;
  ctx.variables = &variables;
  return ctx;
}

namespace {

std::map<std::string, std::string> constraints_of(const std::vector<Item>& items, const EvalContext& ctx) {
  std::map<std::string, std::string> out;
  for (const auto& item : items) {
    json v = evaluate(*item.value, ctx);
    if (!v.is_string()) fail_at(item.loc, "a wildcard constraint must be a regex string, found " + std::string(v.type_name()));
    out[item.name] = v.get<std::string>();
  }
  return out;
}

void flatten_strings(const json& v, const Location& loc, const std::string& what, std::vector<std::string>& out) {
  if (v.is_string()) {
    out.push_back(v.get<std::string>());
  } else if (v.is_array()) {
    for (const auto& e : v) flatten_strings(e, loc, what, out);
  } else {
    fail_at(loc, what + " must be file paths (strings or lists of strings), found " + std::string(v.type_name()));
  }
}

Rule compile_rule(const Workflow& wf, const RuleAst& ast, int index,
                  const std::map<std::string, std::string>& global_constraints) {
  Rule rule;
  rule.index = index;
  rule.name = ast.name;
  EvalContext ctx = wf.static_context();
  auto constraints = global_constraints;
  for (const auto& [k, v] : constraints_of(ast.wildcard_constraints, ctx)) constraints[k] = v;
  for (const auto& item : ast.output) {
    std::vector<std::string> paths;
    flatten_strings(evaluate(*item.value, ctx), item.loc, "outputs of rule '" + ast.name + "'", paths);
    for (const auto& path : paths) {
      OutputSpec spec{item.name, Pattern::parse(path, item.loc), item.temp};
      spec.pattern.constrain(constraints, item.loc);
      rule.outputs.push_back(std::move(spec));
    }
  }
  if (!rule.outputs.empty()) {
    rule.wildcards = rule.outputs.front().pattern.wildcard_names();
    auto sorted = rule.wildcards;
    std::sort(sorted.begin(), sorted.end());
    for (const auto& out : rule.outputs) {
      auto names = out.pattern.wildcard_names();
      std::sort(names.begin(), names.end());
      if (names != sorted)
        fail_at(ast.loc, "all outputs of rule '" + ast.name + "' must use the same wildcards: \"" +
                             rule.outputs.front().pattern.source() + "\" and \"" + out.pattern.source() + "\" differ");
    }
  }
  auto literal_patterns = [](const std::vector<Item>& items) {
    std::vector<std::optional<Pattern>> out;
    for (const auto& item : items)
      out.push_back(item.value->kind == Expr::Kind::String ? std::optional(Pattern::parse(item.value->text, item.loc))
                                                           : std::nullopt);
    return out;
  };
  rule.input_patterns = literal_patterns(ast.input);
  rule.log_patterns = literal_patterns(ast.log);
  rule.program_patterns = literal_patterns(ast.programs);
  if (!rule.outputs.empty() && !ast.has_shell)
    fail_at(ast.loc, "rule '" + ast.name + "' has outputs but no `shell:` command to make them");
  if (ast.has_shell) {
    rule.shell = ShellTemplate::parse(ast.shell, ast.shell_loc);
    auto has_item = [](const std::vector<Item>& items, const std::string& name) {
      return std::any_of(items.begin(), items.end(), [&](const Item& i) { return i.name == name; });
    };
    for (const auto& f : rule.shell.fields) {
      bool ok = true;
      if (f.root == "params") ok = !f.member.empty() && has_item(ast.params, f.member);
      if (f.root == "resources") ok = !f.member.empty() && has_item(ast.resources, f.member);
      if (f.root == "wildcards")
        ok = std::find(rule.wildcards.begin(), rule.wildcards.end(), f.member) != rule.wildcards.end();
      if ((f.root == "input" || f.root == "output" || f.root == "log") && !f.member.empty()) {
        const auto& items = f.root == "input" ? ast.input : f.root == "output" ? ast.output : ast.log;
        ok = has_item(items, f.member);
      }
      if (!ok) fail_at(ast.shell_loc, "shell command of rule '" + ast.name + "': " + f.text + " names nothing in the rule");
    }
  }
  return rule;
}

}  // namespace

Workflow load_workflow_source(Disk& disk, const std::string& source, const std::string& path,
                              const ConfigOptions& options) {
  Workflow wf;
  wf.ast = parse_workflow(source, path);
  wf.config = json::object();
  EvalContext bare;
  json empty = json::object();
  bare.config = &empty;
  for (const auto& file : wf.ast.configfiles) {
    json name = evaluate(*file, bare);
    if (!name.is_string()) fail_at(file->loc, "configfile: expects a path string");
    merge_into(wf.config, load_json_file(disk, name.get<std::string>()));
  }
  for (const auto& file : options.configfiles) merge_into(wf.config, load_json_file(disk, file));
  for (const auto& assignment : options.overrides) apply_override(wf.config, assignment);

  for (const auto& a : wf.ast.assignments) {
    if (a.name == "config" || a.name == "wildcards")
      fail_at(a.loc, "'" + a.name + "' is reserved and cannot be assigned");
    wf.variables[a.name] = evaluate(*a.value, wf.static_context());
  }
  auto global_constraints = constraints_of(wf.ast.wildcard_constraints, wf.static_context());
  for (std::size_t i = 0; i < wf.ast.rules.size(); ++i) {
    wf.rules.push_back(compile_rule(wf, wf.ast.rules[i], static_cast<int>(i), global_constraints));
    wf.rule_index[wf.rules.back().name] = static_cast<int>(i);
    if (wf.ast.rules[i].default_target) wf.default_rule = static_cast<int>(i);
  }
  for (const auto& order : wf.ast.ruleorders) {
    std::vector<int> ids;
    for (const auto& name : order) {
      auto it = wf.rule_index.find(name);
      if (it == wf.rule_index.end()) fail_at(wf.ast.ruleorder_loc, "ruleorder names an unknown rule '" + name + "'");
      ids.push_back(it->second);
    }
    for (std::size_t a = 0; a < ids.size(); ++a)
      for (std::size_t b = a + 1; b < ids.size(); ++b) wf.preferred.insert({ids[a], ids[b]});
  }
  return wf;
}

Workflow load_workflow(Disk& disk, const std::string& path, const ConfigOptions& options) {
  auto source = disk.read_file(path);
  if (!source) throw Error(path + ": cannot read the workflow file");
  return load_workflow_source(disk, *source, path, options);
}

}  // namespace flow
