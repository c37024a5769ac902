// Exports a results-schema HDF5 recording as CSV, for people without HDF5 tools.
#include <CLI/CLI.hpp>
#include <iostream>

#include "ballast/recording.h"

int main(int argc, char** argv) {
  CLI::App app{"Convert a ballast recording (HDF5, results schema) to CSV"};
  std::string in, out;
  app.add_option("input", in, "recording (.h5)")->required();
  app.add_option("output", out, "CSV file to write")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    ballast::write_csv(ballast::read_hdf5(in), out);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
