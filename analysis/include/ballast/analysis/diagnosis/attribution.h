#pragma once
// Which mechanism explains the residual. A mechanism's signature is what switching it on (at its
// typical parameters) does to the simulated features, in the same standard-error units as the
// residual's t. Each candidate is fitted as amplitude x signature (amplitude >= 0: a mechanism adds
// its effect, it cannot be switched on negatively), and ranked by an information criterion:
//   criterion = sum (t_i - a d_i)^2 + k ln N
// with k the number of parameters the fit adjusts and N the number of features (BIC), against the null
// model's sum t_i^2. There is a finding only if some feature is outside the scatter (|t| above
// t_threshold) and the best candidate beats the null by at least `evidence` (6 on the BIC scale
// is "strong evidence", Kass & Raftery 1995).
#include <string>
#include <vector>

#include "ballast/analysis/diagnosis/residuals.h"

namespace ballast::analysis::diagnosis {

// BIC: the chi-square left plus k ln N for k parameters and N features.
double criterion(double chi2, std::size_t parameters, std::size_t features);

struct Signature {
  std::string mechanism;
  std::size_t parameters = 1;
  std::vector<double> change;  // per residual, in the residual's order: (sim_on - sim_off) / standard_error
};

// The signature of one mechanism from the base simulation's and the switched-on simulation's
// features, normalised by the residuals' standard errors (features missing on a side count zero).
Signature signature(const std::string& mechanism, std::size_t parameters, const std::vector<Residual>& residuals,
                    const FeatureTable& base, const FeatureTable& switched_on);

// The features a refit of the mechanism answers to: those its signature moves by at least `t`
// standard errors. All of them where it moves none that far.
std::vector<Residual> moved_by(const std::vector<Residual>& residuals, const Signature& s, double t);

struct Candidate {
  std::string mechanism;
  std::size_t parameters = 0;
  double amplitude = 0;   // of the typical step that fits best
  double chi2 = 0;        // left after the fit
  double explained = 0;   // 1 - chi2 / null chi2
  double criterion = 0;
  bool refitted = false;  // chi2 from simulations at refitted parameters, not from amplitude x signature
};

struct RankSettings {
  double t_threshold = 3.0;
  double evidence = 6.0;
};

struct Ranking {
  double null_chi2 = 0;
  std::vector<Candidate> candidates;  // best (lowest criterion) first
  bool finding = false;
  std::string reason;                 // why there is, or is not, a finding
};

Ranking rank(const std::vector<Residual>& residuals, const std::vector<Signature>& signatures,
             const RankSettings& settings = {});

// Takes chi2 for candidate k from simulations at its refitted parameters, then sorts and decides again.
void take_refitted(Ranking& ranking, std::size_t k, double chi2, const std::vector<Residual>& residuals,
                   const RankSettings& settings = {});

// Removes candidate k (its refit could not be simulated), then decides again.
void drop_candidate(Ranking& ranking, std::size_t k, const std::vector<Residual>& residuals,
                    const RankSettings& settings = {});

}  // namespace ballast::analysis::diagnosis
