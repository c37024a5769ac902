#include "flow/config.h"

#include "flow/error.h"

namespace flow {

using nlohmann::json;

json load_json_file(Disk& disk, const std::string& path) {
  auto text = disk.read_file(path);
  if (!text) throw Error(path + ": cannot read the config file");
  try {
    return json::parse(*text);
  } catch (const json::parse_error& e) {
    // Turn the byte offset into line:column.
    std::size_t offset = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text->size());
    int line = 1, col = 1;
    for (std::size_t i = 0; i < offset; ++i) {
      if ((*text)[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    fail_at(Location{path, line, col}, "invalid JSON: " + what);
  }
}

void merge_into(json& base, const json& patch) {
  if (!base.is_object() || !patch.is_object()) {
    base = patch;
    return;
  }
  for (auto it = patch.begin(); it != patch.end(); ++it) {
    if (base.contains(it.key()) && base[it.key()].is_object() && it.value().is_object())
      merge_into(base[it.key()], it.value());
    else
      base[it.key()] = it.value();
  }
}

void apply_override(json& config, const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--config " + assignment + ": expected KEY=VALUE (KEY may be dotted: materials.Kieselkalk.young=28e9)");
  std::string key = assignment.substr(0, eq);
  std::string text = assignment.substr(eq + 1);
  json value;
  try {
    value = json::parse(text);
  } catch (const json::parse_error&) {
    value = text;
  }
  json* node = &config;
  std::size_t start = 0;
  for (;;) {
    std::size_t dot = key.find('.', start);
    std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw Error("--config " + assignment + ": empty key part in '" + key + "'");
    if (!node->is_object()) {
      if (!node->is_null())
        throw Error("--config " + assignment + ": '" + key.substr(0, start ? start - 1 : 0) +
                    "' is a " + node->type_name() + ", not an object");
      *node = json::object();
    }
    node = &(*node)[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  *node = value;
}

}  // namespace flow
