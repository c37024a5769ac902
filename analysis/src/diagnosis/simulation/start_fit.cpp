#include "ballast/analysis/diagnosis/start_fit.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "ballast/analysis/compression_metrics.h"
#include "ballast/analysis/error.h"
#include "ballast/analysis/diagnosis/residuals.h"
#include "ballast/analysis/recording_analysis.h"

namespace ballast::analysis::diagnosis {
namespace {

// A Hertzian contact's stiffness at a given force goes as E*^(2/3): the first step's slope.
constexpr double kHertzExponent = 2.0 / 3.0;

}  // namespace

std::vector<double> compression_slopes(const std::vector<Recording>& recordings, const FeatureSettings& features) {
  std::vector<double> slopes;
  for (std::size_t k = 0; k < recordings.size(); ++k) {
    const Recording& r = recordings[k];
    if (r.meta.test_kind != TestKind::compression) continue;
    const ForcePathSeries s = force_path_of(r, "recording " + std::to_string(k + 1));
    slopes.push_back(compression_metrics(s.force, s.path, features.compression).stiffness);
  }
  return slopes;
}

StartFitResult fit_start(VariantRunner& runner, const dem::ModelVariant& base, const std::vector<Recording>& recordings,
                         const std::vector<std::uint64_t>& seeds, const std::string& parameter, double floor_fraction,
                         int max_evaluations) {
  const dem::ModelParameter& p = dem::find_model_parameter(parameter);
  const FeatureSettings features = feature_settings(runner.study());
  const std::vector<double> measured = compression_slopes(recordings, features);
  if (measured.size() < 2 || seeds.size() < 2)
    throw AnalysisError("start fit: " + std::to_string(measured.size()) + " compression recording(s) and " +
                        std::to_string(seeds.size()) + " seed(s); each side needs at least two, for its scatter");
  StartFit fit;
  fit.parameter = parameter;
  fit.before = base.ballast.*p.field;
  fit.measured = moments(measured).mean;
  if (!(fit.measured > 0)) throw AnalysisError("start fit: the recordings' mean compression slope is not positive");
  const auto standard_error = [&](const std::vector<double>& v) {
    return std::max(moments(v).sd, floor_fraction * std::abs(fit.measured)) / std::sqrt(static_cast<double>(v.size()));
  };
  fit.standard_error = standard_error(measured);

  const double lo = std::log(p.lo), hi = std::log(p.hi), x0 = std::clamp(std::log(fit.before), lo, hi);
  // The start and the bounds exactly: exp(log(x)) can be an ulp off x, and a chaotic packing turns an
  // ulp of the modulus into another run.
  auto value_at = [&](double log_value) {
    if (log_value == lo) return p.lo;
    if (log_value == hi) return p.hi;
    return log_value == std::log(fit.before) ? fit.before : std::exp(log_value);
  };
  auto variant_at = [&](double log_value) {
    dem::ModelVariant v = base;
    v.ballast.*p.field = value_at(log_value);
    return v;
  };
  std::vector<TestRequest> tests;
  for (std::uint64_t seed : seeds) tests.push_back({TestKind::compression, 0, seed});
  std::map<double, std::vector<double>> simulated;  // by log value: the simulations' B, one per seed
  auto slopes_at = [&](double log_value) -> const std::vector<double>& {
    if (!simulated.count(log_value))
      simulated[log_value] = compression_slopes(runner.run_all(variant_at(log_value), tests), features);
    return simulated[log_value];
  };
  auto g = [&](double log_value) {
    const double b = moments(slopes_at(log_value)).mean;
    if (!(b > 0)) throw AnalysisError("start fit: the simulations' mean compression slope is not positive");
    return std::log(b / fit.measured);
  };
  // The difference is judged on its standard error, as the residuals' t: with the simulations'
  // own spread (the start's) beside the recordings'. On the tiny box B scatters by a third from seed
  // to seed, and the recordings' error alone asked for more than the chaos lets any modulus give.
  fit.simulated_standard_error = standard_error(slopes_at(x0));
  fit.tolerance = std::hypot(fit.standard_error, fit.simulated_standard_error);
  const Root root = monotone_root(g, x0, kHertzExponent, lo, hi, {std::log1p(fit.tolerance / fit.measured), max_evaluations});
  fit.after = value_at(root.x);
  fit.simulated_before = moments(simulated.at(x0)).mean;
  fit.simulated_after = moments(simulated.at(root.x)).mean;
  fit.evaluations = root.evaluations;
  fit.converged = root.converged;
  fit.at_bound = root.at_bound;
  return {fit, variant_at(root.x)};
}

nlohmann::json StartFit::to_json() const {
  return {{"parameter", parameter},
          {"before", before},
          {"after", after},
          {"measured_slope", measured},
          {"standard_error", standard_error},
          {"simulated_standard_error", simulated_standard_error},
          {"tolerance", tolerance},
          {"simulated_slope_before", simulated_before},
          {"simulated_slope_after", simulated_after},
          {"evaluations", evaluations},
          {"converged", converged},
          {"at_bound", at_bound}};
}

std::string StartFit::sentence() const {
  std::ostringstream s;
  s << std::setprecision(3) << "The starting model was fitted to the recordings' compression slope first, as the "
    << "paper fitted its Hertz-Mindlin set: " << parameter << " " << before << " -> " << after << " (SI), B "
    << simulated_before / 1e6 << " -> " << simulated_after / 1e6 << " kN/mm against " << measured / 1e6 << " +- "
    << standard_error / 1e6 << " kN/mm recorded (to within " << tolerance / 1e6
    << " kN/mm with the simulations' own spread; " << evaluations << " evaluations)";
  if (converged) {
    s << ".";
  } else if (at_bound) {
    s << "; the end of its range does not reach the recordings' B, so at this scale the packing, not " << parameter
      << ", keeps the specimens too soft.";
  } else {
    s << "; not within that after the evaluations allowed.";
  }
  return s.str();
}

}  // namespace ballast::analysis::diagnosis
