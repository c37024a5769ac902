#pragma once
// The workflow's config: JSON files merged in order (objects merge key by key, anything else is
// replaced), then `key.sub=value` overrides from the command line.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flow/disk.h"

namespace flow {

struct ConfigOptions {
  std::vector<std::string> configfiles;  // --configfile, merged after the workflow's own
  std::vector<std::string> overrides;    // --config key.sub=value
};

nlohmann::json load_json_file(Disk& disk, const std::string& path);
void merge_into(nlohmann::json& base, const nlohmann::json& patch);
// The value is JSON if it parses as JSON (numbers, true, [1,2], {"a":1}), otherwise a string.
void apply_override(nlohmann::json& config, const std::string& assignment);

}  // namespace flow
