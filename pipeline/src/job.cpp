#include "flow/job.h"

#include "flow/eval.h"

namespace flow {

using nlohmann::json;

std::string job_key(const std::string& rule, const Wildcards& wildcards) {
  if (wildcards.empty()) return rule;
  std::string key = rule + "[";
  for (std::size_t i = 0; i < wildcards.size(); ++i)
    key += (i ? "," : "") + wildcards[i].first + "=" + wildcards[i].second;
  return key + "]";
}

std::string normalize_path(std::string path) {
  while (path.size() > 2 && path[0] == '.' && path[1] == '/') path.erase(0, 2);
  for (std::size_t p; (p = path.find("//")) != std::string::npos;) path.erase(p, 1);
  for (std::size_t p; (p = path.find("/./")) != std::string::npos;) path.erase(p, 2);
  return path;
}

namespace {

void collect_paths(const json& v, const Item& item, const Wildcards& wc, const std::string& what,
                   std::vector<std::string>& out) {
  if (v.is_string()) {
    out.push_back(normalize_path(Pattern::parse(v.get<std::string>(), item.loc).format(wc, what)));
  } else if (v.is_array()) {
    for (const auto& e : v) collect_paths(e, item, wc, what, out);
  } else {
    fail_at(item.loc, what + " must be file paths (strings or lists of strings), found " + std::string(v.type_name()));
  }
}

void paths_of(const std::vector<Item>& items, const std::vector<std::optional<Pattern>>& patterns,
              const EvalContext& ctx, const std::string& what, std::vector<std::string>& out,
              std::vector<NamedRange>& names) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Item& item = items[i];
    std::size_t begin = out.size();
    try {
      if (patterns[i]) out.push_back(normalize_path(patterns[i]->format(*ctx.wildcards, what)));
      else collect_paths(evaluate(*item.value, ctx), item, *ctx.wildcards, what, out);
    } catch (const Error& e) {
      std::string msg = e.what();
      if (msg.rfind(item.loc.file, 0) == 0) throw;
      fail_at(item.loc, msg);
    }
    if (!item.name.empty()) names.push_back(NamedRange{item.name, begin, out.size()});
  }
}

long long integer_of(const json& v, const Location& loc, const std::string& what) {
  if (v.is_number_integer()) return v.get<long long>();
  if (v.is_number_float() && v.get<double>() == static_cast<double>(static_cast<long long>(v.get<double>())))
    return static_cast<long long>(v.get<double>());
  fail_at(loc, what + " must be an integer, found " + v.dump());
}

}  // namespace

JobInstance instantiate(const Workflow& wf, int rule_index, Wildcards wildcards) {
  const Rule& rule = wf.rules[static_cast<std::size_t>(rule_index)];
  const RuleAst& ast = wf.ast_of(rule);
  JobInstance job;
  job.rule = rule_index;
  job.wildcards = std::move(wildcards);
  job.key = job_key(rule.name, job.wildcards);
  EvalContext ctx = wf.static_context();
  ctx.wildcards = &job.wildcards;

  for (const auto& out : rule.outputs) {
    job.outputs.push_back(normalize_path(out.pattern.format(job.wildcards, "output")));
    job.output_temp.push_back(out.temp);
    if (!out.name.empty()) {
      if (!job.output_names.empty() && job.output_names.back().name == out.name) {
        job.output_names.back().end = job.outputs.size();
      } else {
        job.output_names.push_back(NamedRange{out.name, job.outputs.size() - 1, job.outputs.size()});
      }
    }
  }
  paths_of(ast.input, rule.input_patterns, ctx, "input of rule '" + rule.name + "'", job.inputs, job.input_names);
  paths_of(ast.log, rule.log_patterns, ctx, "log of rule '" + rule.name + "'", job.logs, job.log_names);
  std::vector<NamedRange> unused;
  paths_of(ast.programs, rule.program_patterns, ctx, "program of rule '" + rule.name + "'", job.programs, unused);

  EvalContext formatted = ctx;
  formatted.format_strings = true;
  job.params = json::object();
  for (const auto& item : ast.params) {
    try {
      job.params[item.name] = evaluate(*item.value, formatted);
    } catch (const Error& e) {
      std::string msg = e.what();
      if (msg.rfind(item.loc.file, 0) == 0) throw;
      fail_at(item.loc, msg);
    }
  }
  job.params_json = job.params.dump();
  if (ast.threads) {
    long long t = integer_of(evaluate(*ast.threads, formatted), ast.threads->loc, "threads");
    if (t < 1) fail_at(ast.threads->loc, "threads must be at least 1, found " + std::to_string(t));
    job.threads = static_cast<int>(t);
  }
  for (const auto& item : ast.resources)
    job.resources.emplace_back(item.name, integer_of(evaluate(*item.value, formatted), item.loc,
                                                     "resource '" + item.name + "'"));
  return job;
}

namespace {

std::string join(const std::vector<std::string>& paths, std::size_t begin, std::size_t end, bool quote) {
  std::string out;
  for (std::size_t i = begin; i < end; ++i) {
    if (i > begin) out += ' ';
    out += quote ? shell_quote(paths[i]) : paths[i];
  }
  return out;
}

std::string render_paths(const ShellField& f, const std::vector<std::string>& paths,
                         const std::vector<NamedRange>& names, const std::string& key) {
  std::size_t begin = 0, end = paths.size();
  if (!f.member.empty()) {
    for (const auto& n : names)
      if (n.name == f.member) {
        begin = n.begin;
        end = n.end;
      }
  }
  if (f.index >= 0) {
    std::size_t i = begin + static_cast<std::size_t>(f.index);
    if (i >= end) throw Error("job " + key + ": " + f.text + " is out of range (" + std::to_string(end - begin) + " paths)");
    return join(paths, i, i + 1, f.quote);
  }
  return join(paths, begin, end, f.quote);
}

}  // namespace

std::string render_command(const Workflow& wf, const JobInstance& job, const std::vector<std::string>& outputs,
                           int threads) {
  const ShellTemplate& t = wf.rules[static_cast<std::size_t>(job.rule)].shell;
  std::string out = t.literals.empty() ? std::string() : t.literals[0];
  for (std::size_t i = 0; i < t.fields.size(); ++i) {
    const ShellField& f = t.fields[i];
    std::string text;
    if (f.root == "input") {
      text = render_paths(f, job.inputs, job.input_names, job.key);
    } else if (f.root == "output") {
      text = render_paths(f, outputs, job.output_names, job.key);
    } else if (f.root == "log") {
      text = render_paths(f, job.logs, job.log_names, job.key);
    } else if (f.root == "threads") {
      text = std::to_string(threads);
    } else if (f.root == "wildcards") {
      const std::string* v = find_wildcard(job.wildcards, f.member);
      text = v ? *v : std::string();
      if (f.quote) text = shell_quote(text);
    } else if (f.root == "resources") {
      for (const auto& [name, value] : job.resources)
        if (name == f.member) text = std::to_string(value);
    } else if (f.root == "params") {
      const json& v = job.params.at(f.member);
      // Strings go in as they are (Snakemake's behaviour); structured values as one shell word of JSON.
      if (v.is_string()) text = f.quote ? shell_quote(v.get<std::string>()) : v.get<std::string>();
      else if (v.is_object() || v.is_array()) text = shell_quote(v.dump());
      else text = f.quote ? shell_quote(v.dump()) : v.dump();
    }
    out += text;
    out += t.literals[i + 1];
  }
  return out;
}

}  // namespace flow

