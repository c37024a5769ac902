#include "flow/slurm_options.h"

#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "flow/error.h"

namespace flow {

using nlohmann::json;

SlurmRuleOptions SlurmRuleOptions::overlaid(const SlurmRuleOptions& over) const {
  SlurmRuleOptions r = *this;
  if (over.partition) r.partition = over.partition;
  if (over.account) r.account = over.account;
  if (over.runtime_min) r.runtime_min = over.runtime_min;
  if (over.mem_mb) r.mem_mb = over.mem_mb;
  r.flags.insert(r.flags.end(), over.flags.begin(), over.flags.end());
  return r;
}

SlurmRuleOptions SlurmOptions::for_rule(const std::string& rule) const {
  auto it = rules.find(rule);
  return it == rules.end() ? defaults : defaults.overlaid(it->second);
}

namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const {
    throw Error(path_ + ": key " + key + ": expected " + expected);
  }

  void only_keys(const json& j, const std::string& where, const std::set<std::string>& allowed) const {
    if (!j.is_object()) fail(where.empty() ? "(top level)" : where, "an object");
    for (const auto& [k, v] : j.items())
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(where.empty() ? k : where + "." + k, "one of " + list + " (unknown key)");
      }
  }

  SlurmRuleOptions rule(const json& j, const std::string& where) const {
    only_keys(j, where, {"partition", "account", "flags", "runtime", "mem_mb"});
    SlurmRuleOptions r;
    for (const char* k : {"partition", "account"})
      if (j.contains(k)) {
        if (!j[k].is_string() || j[k].get<std::string>().empty()) fail(where + "." + k, "a non-empty string");
        (std::string(k) == "partition" ? r.partition : r.account) = j[k].get<std::string>();
      }
    if (j.contains("flags")) {
      const json& f = j["flags"];
      if (!f.is_array()) fail(where + ".flags", "an array of strings, e.g. [\"--qos=normal\"]");
      for (std::size_t i = 0; i < f.size(); ++i) {
        if (!f[i].is_string() || f[i].get<std::string>().rfind("-", 0) != 0)
          fail(where + ".flags[" + std::to_string(i) + "]", "an sbatch option starting with '-'");
        r.flags.push_back(f[i].get<std::string>());
      }
    }
    if (j.contains("runtime")) r.runtime_min = positive(j["runtime"], where + ".runtime", "minutes");
    if (j.contains("mem_mb")) r.mem_mb = positive(j["mem_mb"], where + ".mem_mb", "megabytes");
    return r;
  }

  long long positive(const json& v, const std::string& key, const std::string& unit) const {
    if (!v.is_number_integer() || v.get<long long>() <= 0) fail(key, "a positive integer (" + unit + ")");
    return v.get<long long>();
  }

  double seconds(const json& v, const std::string& key, double min) const {
    if (!v.is_number() || v.get<double>() < min) fail(key, "a number of seconds >= " + std::to_string(min));
    return v.get<double>();
  }

 private:
  std::string path_;
};

}  // namespace

SlurmOptions load_slurm_options(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the SLURM settings file");
  std::stringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = json::parse(text.str());
  } catch (const json::parse_error& e) {
    throw Error(path + ": not valid JSON: " + e.what());
  }
  Reader r(path);
  r.only_keys(j, "", {"default", "rules", "poll_s", "array_min", "status_wait_s"});
  SlurmOptions o;
  if (j.contains("default")) o.defaults = r.rule(j["default"], "default");
  if (j.contains("rules")) {
    if (!j["rules"].is_object()) r.fail("rules", "an object mapping rule names to settings");
    for (const auto& [name, v] : j["rules"].items()) o.rules[name] = r.rule(v, "rules." + name);
  }
  if (j.contains("poll_s")) o.poll_s = r.seconds(j["poll_s"], "poll_s", 0.2);
  if (j.contains("status_wait_s")) o.status_wait_s = r.seconds(j["status_wait_s"], "status_wait_s", 0);
  if (j.contains("array_min")) o.array_min = static_cast<std::size_t>(r.positive(j["array_min"], "array_min", "jobs"));
  return o;
}

}  // namespace flow
