// clump-template: the study's clump template, checked, with the numbers a DEM user compares
// (volume, mass, inertia, longest axis, enclosing sphere, shape descriptors, clumps per specimen).
//   clump-template -c config/paper.json [-p quick] [-o template.json]
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "ballast/atomic_file.h"
#include "ballast/config.h"
#include "ballast/dem/geometry/clump_count.h"
#include "ballast/dem/geometry/clump_template.h"
#include "ballast/dem/geometry/shape_descriptors.h"

namespace {

nlohmann::json describe(const ballast::Study& study) {
  using namespace ballast::dem;
  const ClumpTemplate t = build_clump_template(study.clump);
  const ShapeDescriptors d = describe_shape(t);
  nlohmann::json j;
  j["spheres"] = study.clump.size();
  j["volume_m3"] = t.volume;
  j["longest_axis_m"] = t.longest_axis;
  j["enclosing_radius_m"] = t.enclosing_radius;
  j["principal_moments_per_density_m5"] = {t.principal_moments_per_density[0], t.principal_moments_per_density[1],
                                           t.principal_moments_per_density[2]};
  j["extents_m"] = {d.long_extent, d.intermediate_extent, d.short_extent};
  j["elongation"] = d.elongation;
  j["flatness"] = d.flatness;
  j["sphericity"] = d.sphericity;
  j["hull_volume_m3"] = d.hull_volume;
  j["hull_area_m2"] = d.hull_area;
  for (const std::string& name : study.ballasts) {
    const double density = study.material(name).density;
    j["ballasts"][name] = {{"mass_kg", t.mass(density)},
                           {"clumps_per_specimen", clump_count(study.specimen.mass, density, t.volume)}};
  }
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Checks the study's clump template (exact non-overlap, connectedness) and prints its volume, "
               "inertia, longest axis, minimal enclosing sphere, elongation, flatness, sphericity and the "
               "clump count of a specimen for each ballast, as JSON."};
  std::string config, profile, output;
  app.add_option("-c,--config", config, "study configuration (config/paper.json)")->required()->check(CLI::ExistingFile);
  app.add_option("-p,--profile", profile, "profile of the configuration (full, quick)");
  app.add_option("-o,--output", output, "write the JSON here instead of standard output");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::string text = describe(ballast::load_study(config, profile)).dump(2) + "\n";
    if (output.empty())
      std::cout << text;
    else
      ballast::write_text_atomically(output, text);
    return 0;
  } catch (const ballast::dem::TemplateError& e) {
    std::cerr << "clump-template: " << config << ": /clump/spheres: " << e.what() << std::endl;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "clump-template: " << e.what() << std::endl;
    return 1;
  }
}
