#pragma once
// The refit's command-line options, the same in diagnose and blind-benchmark.
#include <CLI/CLI.hpp>

#include "ballast/analysis/diagnosis/diagnose.h"

inline void add_refit_options(CLI::App& app, ballast::analysis::diagnosis::DiagnosisSettings& s) {
  app.add_option("--refit-while-left", s.refit_while_left,
                 "after the first candidates, refit further ones (those whose signature explained nothing "
                 "included) while every refit leaves more than this share of the chi-square, e.g. 0.5; 0: off (each "
                 "further refit is another chance to fit the chaos of the simulations)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--refit-max", s.refit_max, "most candidates refitted when refitting further ones")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--refit-on-moved", s.refit_on_moved,
                 "the refit minimises the chi-square of the features its candidate's signature moves by at least "
                 "this many standard errors (where its step moves none that far, those it moves at the refit's first "
                 "guess of its strength; all, where that moves none either), not of every feature, whose rest the "
                 "specimens' chaos rerolls at each evaluation; ranking and held-out seeds still judge on all; 0: all")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--refit-partners", s.refit_partners,
               "refit the finding's main parameter again together with what it trades off against (contact "
               "yielding: beta and the Young's modulus; stress-dependent friction: c2 and the friction; rolling "
               "resistance: the friction; frame compliance: the Young's modulus), kept where the chi-square falls by "
               "more than ln N per partner and, with held-out seeds, by more than the scatter there");
  app.add_flag("!--no-final-on-every-seed", s.final_on_every_seed,
               "keep the refit's value of a finding the held-out seeds confirmed, rather than refitting it on the "
               "refit's and the held-out seeds together");
  app.add_option("--held-out-seeds", s.held_out_seeds,
                 "specimen seeds the refit does not see: the base and every refitted variant are simulated on them "
                 "too, and the finding is the candidate that beats the unchanged model there (none: the refit's "
                 "own minimum decides, which chaos biases low)");
}
