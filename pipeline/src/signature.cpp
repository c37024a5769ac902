#include "flow/signature.h"

namespace flow {

using nlohmann::json;

std::optional<Digest> job_signature(const Graph& graph, JobId id, FileHashes& hashes) {
  const GraphJob& job = graph.jobs[id];
  Hasher h;
  h.field("flow-signature-1");
  h.field(job.command);
  h.field(job.spec.params_json);
  auto files = [&](const char* tag, const std::vector<FileId>& list) -> bool {
    h.field(tag);
    for (FileId f : list) {
      auto d = hashes.digest(f);
      if (!d) return false;
      h.field(graph.paths[f]);
      h.update(std::string_view(reinterpret_cast<const char*>(d->data()), d->size()));
    }
    return true;
  };
  if (!files("inputs", job.inputs) || !files("programs", job.programs)) return std::nullopt;
  h.field("outputs");
  for (FileId f : job.outputs) h.field(graph.paths[f]);
  return h.finish();
}

json digest_map(const Graph& graph, const std::vector<FileId>& files, FileHashes& hashes) {
  json out = json::object();
  for (FileId f : files) {
    auto d = hashes.digest(f);
    out[graph.paths[f]] = d ? json(to_hex(*d)) : json(nullptr);
  }
  return out;
}

namespace {

std::string short_text(const json& v) {
  std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.size() > 120) s = s.substr(0, 117) + "...";
  return s;
}

void diff_json(const std::string& path, const json& before, const json& after, std::vector<std::string>& out) {
  if (before == after) return;
  if (before.is_object() && after.is_object()) {
    for (auto it = before.begin(); it != before.end(); ++it) {
      std::string sub = path + "." + it.key();
      if (!after.contains(it.key())) out.push_back(sub + ": removed (was " + short_text(it.value()) + ")");
      else diff_json(sub, it.value(), after[it.key()], out);
    }
    for (auto it = after.begin(); it != after.end(); ++it)
      if (!before.contains(it.key())) out.push_back(path + "." + it.key() + ": added " + short_text(it.value()));
    return;
  }
  if (before.is_array() && after.is_array() && before.size() == after.size()) {
    for (std::size_t i = 0; i < before.size(); ++i) diff_json(path + "[" + std::to_string(i) + "]", before[i], after[i], out);
    return;
  }
  out.push_back(path + ": " + before.dump() + " -> " + after.dump());
}

std::string one_line(std::string s) {
  for (std::size_t p; (p = s.find('\n')) != std::string::npos;) s.replace(p, 1, "\\n");
  return s;
}

void diff_files(const char* added, const char* changed, const char* removed, const json& before, const json& after,
                std::vector<std::string>& out) {
  for (auto it = after.begin(); it != after.end(); ++it) {
    if (!before.contains(it.key())) out.push_back(std::string(added) + ": " + it.key());
    else if (before[it.key()] != it.value()) out.push_back(std::string(changed) + ": " + it.key());
  }
  for (auto it = before.begin(); it != before.end(); ++it)
    if (!after.contains(it.key())) out.push_back(std::string(removed) + ": " + it.key());
}

}  // namespace

std::vector<std::string> explain_change(const Graph& graph, JobId id, FileHashes& hashes,
                                        const std::string& recorded_provenance, bool inputs_known) {
  const GraphJob& job = graph.jobs[id];
  std::vector<std::string> out;
  json old = json::parse(recorded_provenance, nullptr, false);
  if (old.is_discarded() || !old.is_object()) return {"the recorded state cannot be read; running again"};
  // The template is what a user edits; a rendered command that differs only through params,
  // paths or wildcards is explained by those instead.
  const std::string& shell = *job.shell;
  if (old.value("shell", shell) != shell)
    out.push_back("shell command changed: '" + one_line(old.value("shell", std::string())) + "' -> '" +
                  one_line(shell) + "'");
  diff_json("params", old.value("params", json::object()), job.spec.params, out);
  if (!inputs_known) return out;
  diff_files("input added", "input changed", "input removed", old.value("inputs", json::object()),
             digest_map(graph, job.inputs, hashes), out);
  diff_files("program added", "code changed", "program removed", old.value("programs", json::object()),
             digest_map(graph, job.programs, hashes), out);
  json outputs = json::object();
  for (FileId f : job.outputs) outputs[graph.paths[f]] = true;
  json old_outputs = json::object();
  const json recorded_outputs = old.value("outputs", json::object());
  for (auto it = recorded_outputs.begin(); it != recorded_outputs.end(); ++it) old_outputs[it.key()] = true;
  if (outputs != old_outputs) out.push_back("outputs renamed");
  if (out.empty() && old.value("command", std::string()) != job.command)
    out.push_back("command changed: '" + one_line(old.value("command", std::string())) + "' -> '" +
                  one_line(job.command) + "'");
  if (out.empty()) out.push_back("signature changed (recorded by another version of flow)");
  return out;
}

}  // namespace flow
