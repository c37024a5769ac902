#include "ballast/analysis/diagnosis/attribution.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ballast/analysis/error.h"

namespace ballast::analysis::diagnosis {
namespace {

double mean_of(const FeatureTable& t, const std::string& key, bool* found) {
  const auto it = t.find(key);
  *found = it != t.end() && !it->second.empty();
  if (!*found) return 0;
  double sum = 0;
  for (double x : it->second) sum += x;
  return sum / static_cast<double>(it->second.size());
}

// Sorts the candidates by criterion and says whether the best one is a finding.
void decide(const std::vector<Residual>& residuals, const RankSettings& settings, Ranking& out) {
  out.finding = false;
  std::stable_sort(out.candidates.begin(), out.candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.criterion < b.criterion; });
  const auto worst = std::max_element(residuals.begin(), residuals.end(),
                                      [](const Residual& a, const Residual& b) { return std::abs(a.t) < std::abs(b.t); });
  std::ostringstream why;
  if (std::abs(worst->t) <= settings.t_threshold) {
    why << "every feature is inside the scatter (largest |t| = " << std::abs(worst->t) << " at " << worst->key
        << ", threshold " << settings.t_threshold << ")";
  } else if (out.candidates.empty() || out.null_chi2 - out.candidates.front().criterion < settings.evidence) {
    why << "features outside the scatter (largest |t| = " << std::abs(worst->t) << " at " << worst->key
        << "), but no candidate beats the unchanged model by " << settings.evidence << " on the criterion";
    if (!out.candidates.empty())
      why << " (best: " << out.candidates.front().mechanism << ", "
          << out.null_chi2 - out.candidates.front().criterion << ")";
  } else {
    out.finding = true;
    why << out.candidates.front().mechanism << " beats the unchanged model by "
        << out.null_chi2 - out.candidates.front().criterion << " on the criterion";
  }
  out.reason = why.str();
}

}  // namespace

double criterion(double chi2, std::size_t parameters, std::size_t features) {
  return chi2 + static_cast<double>(parameters) * std::log(static_cast<double>(features));
}

Signature signature(const std::string& mechanism, std::size_t parameters, const std::vector<Residual>& residuals,
                    const FeatureTable& base, const FeatureTable& switched_on) {
  Signature s{mechanism, parameters, {}};
  for (const Residual& r : residuals) {
    bool in_base = false, in_on = false;
    const double off = mean_of(base, r.key, &in_base), on = mean_of(switched_on, r.key, &in_on);
    s.change.push_back(in_base && in_on ? (on - off) / r.standard_error : 0.0);
  }
  return s;
}

std::vector<Residual> moved_by(const std::vector<Residual>& residuals, const Signature& s, double t) {
  std::vector<Residual> out;
  for (std::size_t k = 0; k < residuals.size() && k < s.change.size(); ++k)
    if (std::abs(s.change[k]) >= t) out.push_back(residuals[k]);
  return out.empty() ? residuals : out;
}

Ranking rank(const std::vector<Residual>& residuals, const std::vector<Signature>& signatures,
             const RankSettings& settings) {
  if (residuals.empty()) throw AnalysisError("rank: no residual features (too few repeats on a side?)");
  Ranking out;
  out.null_chi2 = chi_square(residuals);
  for (const Signature& s : signatures) {
    if (s.change.size() != residuals.size())
      throw AnalysisError("rank: the signature of '" + s.mechanism + "' has " + std::to_string(s.change.size()) +
                          " features, the residual " + std::to_string(residuals.size()));
    double td = 0, dd = 0;
    for (std::size_t i = 0; i < residuals.size(); ++i) {
      td += residuals[i].t * s.change[i];
      dd += s.change[i] * s.change[i];
    }
    Candidate c;
    c.mechanism = s.mechanism;
    c.parameters = s.parameters;
    c.amplitude = dd > 0 ? std::max(0.0, td / dd) : 0.0;
    for (std::size_t i = 0; i < residuals.size(); ++i) {
      const double left = residuals[i].t - c.amplitude * s.change[i];
      c.chi2 += left * left;
    }
    c.explained = out.null_chi2 > 0 ? 1.0 - c.chi2 / out.null_chi2 : 0.0;
    c.criterion = criterion(c.chi2, c.parameters, residuals.size());
    out.candidates.push_back(c);
  }
  decide(residuals, settings, out);
  return out;
}

void take_refitted(Ranking& ranking, std::size_t k, double chi2, const std::vector<Residual>& residuals,
                   const RankSettings& settings) {
  Candidate& c = ranking.candidates.at(k);
  c.chi2 = chi2;
  c.explained = ranking.null_chi2 > 0 ? 1.0 - chi2 / ranking.null_chi2 : 0.0;
  c.criterion = criterion(chi2, c.parameters, residuals.size());
  c.refitted = true;
  decide(residuals, settings, ranking);
}

void drop_candidate(Ranking& ranking, std::size_t k, const std::vector<Residual>& residuals,
                    const RankSettings& settings) {
  if (k >= ranking.candidates.size())
    throw AnalysisError("drop_candidate: no candidate " + std::to_string(k) + " of " +
                        std::to_string(ranking.candidates.size()));
  ranking.candidates.erase(ranking.candidates.begin() + static_cast<std::ptrdiff_t>(k));
  decide(residuals, settings, ranking);
}

}  // namespace ballast::analysis::diagnosis
