// Fig. 9: a picture of a simulated specimen in the box, from a specimen snapshot (make-specimen).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <numeric>
#include <sstream>

#include "ballast/atomic_file.h"
#include "ballast/dem/specimen/make_specimen.h"
#include "ballast/paper/plot.h"

int main(int argc, char** argv) {
  CLI::App app{"Draw a specimen snapshot as seen from the front (x-z), spheres shaded by depth: <out>.png, "
               "<out>.svg and <out>.json"};
  std::string snapshot, out;
  app.add_option("snapshot", snapshot, "specimen snapshot (.h5) written by make-specimen")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--out", out, "output path without extension")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    ballast::dem::Simulation sim("cdm");
    const ballast::dem::SpecimenInfo info = ballast::dem::read_specimen_info(snapshot, &sim);
    const auto& s = sim.spheres();
    // Far spheres first, so that nearer ones cover them as in a photograph from -y.
    std::vector<std::size_t> order(s.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.position[a].y() > s.position[b].y(); });
    std::ostringstream data;
    for (std::size_t k : order) {
      char line[128];
      std::snprintf(line, sizeof line, "%.6g %.6g %.6g %.6g\n", s.position[k].x() * 1e3, s.position[k].z() * 1e3,
                    s.radius[k] * 1e3, s.position[k].y() * 1e3);
      data << line;
    }
    const std::string dat = out + ".dat";
    ballast::write_text_atomically(dat, data.str());
    char title[256];
    std::snprintf(title, sizeof title, "Fig. 9: simulated specimen, %s, %d clumps, porosity %.3f (front view)",
                  info.model.c_str(), info.clumps, info.porosity);
    ballast::paper::render_png_and_svg(
        [&](const std::string& terminal, const std::string& output) {
          std::ostringstream g;
          g << "set terminal " << terminal << "\nset output '" << output << "'\n"
            << "set title '" << title << "'\nset size ratio -1\nset xlabel 'x [mm]'\nset ylabel 'z [mm]'\n"
            << "set palette defined (0 '#5b3a1a', 1 '#d9c3a0')\nset cblabel 'depth y [mm]'\n"
            << "plot '" << dat << "' using 1:2:3:4 with circles lc palette fs solid 0.9 border lc rgb '#202020' notitle\n"
            << "set output\n";
          return g.str();
        },
        7, 6, out);
    const nlohmann::json sidecar = {{"title", title}, {"surrogate", false}, {"inputs", {snapshot}},
                                    {"clumps", info.clumps}, {"porosity", info.porosity}, {"model", info.model}};
    ballast::write_text_atomically(out + ".json", sidecar.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "render-specimen: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
