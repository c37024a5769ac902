// analyse: medians and the paper's metrics from results-schema recordings (HDF5).
#include <CLI/CLI.hpp>

#include <iostream>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"Time-shifted (DTW) medians of compression tests, shear medians, and the metrics B, psi, phi and "
               "Eq. 1 of Suhr, Marschnig & Six (2018). Definitions: analysis/README.md"};
  app.require_subcommand(1);
  ballast::analysis::cli::add_compression_command(app);
  ballast::analysis::cli::add_shear_command(app);
  ballast::analysis::cli::add_compare_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "analyse: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
