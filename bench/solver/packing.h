#pragma once
// The benchmark packing: the paper's box (config/paper.json) with 3317 of its clumps, dropped from a
// loose cloud and settled. Made once and kept as a snapshot.
#include <filesystem>

#include "ballast/config.h"
#include "ballast/dem/simulation.h"

namespace ballast::dem::bench {

struct PackingRecipe {
  int clumps = 3317;               // 26 kg of calcite (issue 7)
  std::string material = "calcite_hm";
  double time_step = 1.5e-6;       // s, 0.41 of the Rayleigh step of the 5 mm sphere (E = 150 GPa)
  double skin = 0.5e-3;            // m
};

// Loads `path`, or makes the packing (about a minute) and saves it there first.
Simulation packing(const Study& study, const PackingRecipe& recipe, const std::filesystem::path& path);

}  // namespace ballast::dem::bench
