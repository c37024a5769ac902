// Draws one figure from its spec (paper/figures/*.json) and the recordings it names.
#include <CLI/CLI.hpp>
#include <iostream>

#include "ballast/paper/plot.h"

int main(int argc, char** argv) {
  CLI::App app{"Draw a figure spec (paper/figures/*.json) from results-schema recordings with gnuplot: writes "
               "<out>.png, <out>.svg, the data and script beside them, and <out>.json (inputs, surrogate flag)"};
  std::string spec_file, out, root = ".";
  app.add_option("spec", spec_file, "figure spec (.json)")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--out", out, "output path without extension")->required();
  app.add_option("--root", root, "directory the spec's file patterns are relative to")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const auto spec = ballast::paper::load_figure_spec(spec_file);
    const auto data = ballast::paper::load_figure_data(spec, root, spec_file);
    ballast::paper::draw_figure(spec, data, out);
  } catch (const std::exception& e) {
    std::cerr << "plot-figure: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
