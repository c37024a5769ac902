#pragma once
// The concealed recordings' noise and jitter as command-line options, the same in make-concealed and
// blind-benchmark (there another --noise-seed is another draw of the same benchmark).
#include <CLI/CLI.hpp>

#include "ballast/analysis/diagnosis/concealed.h"

inline void add_noise_options(CLI::App& app, ballast::analysis::diagnosis::ConcealmentNoise& noise) {
  app.add_option("--force-noise", noise.force_noise, "sd of force noise, fraction of the top level")->capture_default_str();
  app.add_option("--path-noise", noise.path_noise, "sd of path noise [m]")->capture_default_str();
  app.add_option("--level-jitter", noise.level_jitter, "sd of the operator's levels, fraction")->capture_default_str();
  app.add_option("--hold-jitter", noise.hold_jitter, "the operator's holds vary uniformly by this fraction")
      ->capture_default_str();
  app.add_option("--noise-seed", noise.noise_seed, "seed of the noise and the jitter")->capture_default_str();
}
