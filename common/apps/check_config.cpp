// Validates a study configuration and prints it resolved for a profile; optionally writes the part
// one model needs as a profile-free study file. The workflow gives each model's jobs that file as
// input, so editing one material changes one file, and the runner's early cutoff stops the rest.
#include <CLI/CLI.hpp>
#include <iostream>

#include "ballast/atomic_file.h"
#include "ballast/config.h"

namespace {

// The resolved configuration restricted to one model: its material, its ballast, the box material.
nlohmann::json restrict_to_model(const ballast::Study& s, const std::string& model) {
  auto it = s.models.find(model);
  if (it == s.models.end()) throw ballast::ConfigError(s.file.string() + ": /models: no model '" + model + "'");
  const ballast::Model& m = it->second;
  nlohmann::json j = s.resolved;
  nlohmann::json materials = nlohmann::json::object();
  // The ballast is itself a material of the study (validation checks it), so it stays too.
  for (const std::string& name : {m.material, m.ballast, s.box_material}) materials[name] = j["materials"][name];
  j["materials"] = materials;
  j["models"] = {{model, j["models"][model]}};
  j["ballasts"] = {m.ballast};
  j["workflow"]["models"] = {model};
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Validate a study configuration (config/paper.json) and print it with a profile applied"};
  std::string file = "config/paper.json", profile, model, output, pointer;
  bool quiet = false;
  app.add_option("config", file, "configuration file")->capture_default_str();
  app.add_option("-p,--profile", profile, "profile to apply (e.g. full, quick)");
  app.add_option("-m,--model", model, "keep only what this model needs (its material, the box material, its ballast)");
  app.add_option("-o,--output", output, "write the resolved, profile-free configuration here instead of printing it");
  app.add_option("-g,--get", pointer,
                 "print one value of the resolved configuration by JSON pointer, e.g. /models/calcite_cdm/law "
                 "(strings bare, anything else as compact JSON)");
  app.add_flag("-q,--quiet", quiet, "print nothing on success");
  CLI11_PARSE(app, argc, argv);
  try {
    const ballast::Study s = ballast::load_study(file, profile);
    nlohmann::json out = model.empty() ? s.resolved : restrict_to_model(s, model);
    if (!profile.empty()) out["workflow"]["profile"] = profile;
    ballast::parse_study(out, output.empty() ? file : output);  // what we write must load again
    if (!pointer.empty()) {
      const nlohmann::json::json_pointer ptr(pointer);
      if (!out.contains(ptr)) throw ballast::ConfigError(file + ": " + pointer + ": no such value");
      const auto& v = out.at(ptr);
      std::cout << (v.is_string() ? v.get<std::string>() : v.dump()) << "\n";
      return 0;
    }
    const std::string text = out.dump(2) + "\n";
    if (!output.empty()) ballast::write_text_atomically(output, text);
    else if (!quiet) std::cout << text;
  } catch (const ballast::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
