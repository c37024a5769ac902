// Validates a study configuration and prints it resolved for a profile, in SI units.
#include <CLI/CLI.hpp>
#include <iostream>

#include "ballast/config.h"

int main(int argc, char** argv) {
  CLI::App app{"Validate a study configuration (config/paper.json) and print it with a profile applied"};
  std::string file = "config/paper.json", profile;
  bool quiet = false;
  app.add_option("config", file, "configuration file")->capture_default_str();
  app.add_option("-p,--profile", profile, "profile to apply (e.g. full, quick)");
  app.add_flag("-q,--quiet", quiet, "print nothing on success");
  CLI11_PARSE(app, argc, argv);
  try {
    ballast::Study s = ballast::load_study(file, profile);
    if (!quiet) std::cout << s.resolved.dump(2) << "\n";
  } catch (const ballast::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
