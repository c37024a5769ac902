#include "ballast/analysis/diagnosis/diagnose.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

#include "ballast/analysis/comparison.h"
#include "ballast/analysis/diagnosis/in_words.h"
#include "ballast/analysis/recording_analysis.h"
#include "ballast/analysis/shear_median.h"

namespace ballast::analysis::diagnosis {
namespace {

// What the diagnosis is at, for someone watching a run of many minutes: the runner prints only a
// line per simulation.
void stage(const std::string& what) { std::cerr << "diagnose: " << what << "\n"; }

std::vector<Recording> of_kind(const std::vector<Recording>& all, TestKind kind, double load) {
  std::vector<Recording> out;
  for (const Recording& r : all)
    if (r.meta.test_kind == kind && (kind == TestKind::compression || std::abs(normal_load_of(r, "") - load) < 1e-6 * load))
      out.push_back(r);
  return out;
}

// Residuals on the keys of `reference` only, so that chi-squares before and after compare alike.
std::vector<Residual> on_keys(const std::vector<Residual>& reference, const std::vector<Residual>& now) {
  std::vector<Residual> out;
  for (const Residual& r : reference) {
    const auto found = std::find_if(now.begin(), now.end(), [&](const Residual& x) { return x.key == r.key; });
    out.push_back(found != now.end() ? *found : r);  // a feature that could not be computed counts as it was
  }
  return out;
}

nlohmann::json residuals_json(const std::vector<Residual>& rs) {
  nlohmann::json a = nlohmann::json::array();
  for (const Residual& r : rs) {
    const FeatureDescription d = describe_feature(r.key);
    a.push_back({{"feature", r.key},
                 {"phase", d.phase},
                 {"unit", d.unit},
                 {"measured", r.measured * d.to_unit},
                 {"simulated", r.simulated * d.to_unit},
                 {"in_scatter", r.in_scatter},
                 {"t", r.t}});
  }
  return a;
}

nlohmann::json refit_json(const Refit& r) {
  nlohmann::json values;
  for (std::size_t k = 0; k < r.names.size(); ++k) values[r.names[k]] = r.values[k];
  nlohmann::json samples = nlohmann::json::array();
  for (const auto& [value, chi2] : r.samples)
    samples.push_back({value, std::isfinite(chi2) ? nlohmann::json(chi2) : nlohmann::json(nullptr)});
  return {{"mechanism", r.mechanism},
          {"values", values},
          {"chi2_before", r.chi2_before},
          {"chi2_after", r.chi2_after},
          {"evaluations", r.evaluations},
          {"stopped_evaluations", r.stopped_evaluations},
          {"converged", r.converged},
          {"seeds", r.seeds},
          {"samples", samples},
          {"objective", r.objective},
          {"objective_at_start", r.objective_at_start}};
}

// The step a mechanism's signature is taken at: its typical values, or those of `steps`.
std::vector<double> step_values(const dem::Mechanism& m, const dem::ModelVariant& base, const nlohmann::json& steps) {
  std::vector<double> values = dem::typical_values(m, base);
  if (!steps.contains(m.name())) return values;
  const auto params = m.parameters(base);
  const nlohmann::json& given = steps.at(m.name());
  for (std::size_t k = 0; k < params.size(); ++k)
    if (given.contains(params[k].name))
      values[k] = dem::parse_parameter(given.at(params[k].name), params[k].dimension, "steps." + m.name() + "." + params[k].name);
  return values;
}

// The tests whose recordings the features of `keys` come from.
std::vector<TestRequest> tests_needed(const std::vector<Residual>& keys, const std::vector<TestRequest>& tests) {
  std::vector<TestRequest> out;
  for (const TestRequest& t : tests)
    if (std::any_of(keys.begin(), keys.end(),
                    [&](const Residual& r) { return feature_needs(r.key, t.kind, t.normal_load); }))
      out.push_back(t);
  return out;
}

// The refit's seeds and the held-out ones.
std::vector<std::uint64_t> every_seed(const DiagnosisSettings& settings) {
  std::vector<std::uint64_t> seeds = settings.seeds;
  seeds.insert(seeds.end(), settings.held_out_seeds.begin(), settings.held_out_seeds.end());
  return seeds;
}

// The base with the mechanism switched on at `values`, its main parameter at exp(log_value) inside
// its range; the values applied.
std::pair<dem::ModelVariant, std::vector<double>> with_main_at(const dem::ModelVariant& base, const dem::Mechanism& m,
                                                               std::vector<double> values, double log_value) {
  const dem::MechanismParameter main = m.parameters(base).front();
  values[0] = std::clamp(std::exp(log_value), std::max(main.lo, 1e-300), main.hi);
  dem::ModelVariant on = base;
  m.apply(on, values);
  return {on, values};
}

// The mechanism's main parameter refitted along its logarithm from exp(x0), the others at
// `values` (line_minimum.h, a first look at x0 + j spacing, |j| <= reach); the objective is the
// chi-square on the keys of `objective_on` with the weights of `before` over `seeds`, infinite where
// the simulations stop, and simulates only the tests those features come from; chi2_after is that
// on all of `before`. Nothing when they stop everywhere.
std::optional<std::pair<Refit, dem::ModelVariant>> refit_along(
    VariantRunner& runner, const dem::ModelVariant& base, const dem::Mechanism& m, const std::vector<double>& values,
    double x0, double spacing, int reach, const std::vector<Residual>& before, const std::vector<Residual>& objective_on,
    const std::vector<TestRequest>& tests, const std::vector<std::uint64_t>& seeds, const FeatureSettings& features,
    const DiagnosisSettings& settings) {
  const std::vector<dem::MechanismParameter> params = m.parameters(base);
  const dem::MechanismParameter& main = params.front();
  auto variant_at = [&](double log_value) { return with_main_at(base, m, values, log_value); };
  const std::vector<TestRequest> objective_tests = tests_needed(objective_on, tests);
  int stopped = 0;
  auto chi2_on = [&](const std::vector<Residual>& keys, const std::vector<TestRequest>& run, double log_value) {
    std::vector<Recording> runs;
    try {
      runs = runner.run_all(variant_at(log_value).first, run, seeds);
    } catch (const SimulationFailed&) {
      ++stopped;
      return std::numeric_limits<double>::infinity();
    }
    return chi_square_with_weights_of(keys, feature_table(runs, features));
  };
  auto objective = [&](double log_value) { return chi2_on(objective_on, objective_tests, log_value); };
  const double lo = std::log(std::max(main.lo, 1e-300)), hi = std::log(main.hi);
  std::vector<std::vector<VariantRunner::Job>> first_look;
  for (double x : line_grid(x0, spacing, reach, lo, hi))
    first_look.push_back(VariantRunner::jobs_of(variant_at(x).first, objective_tests, seeds));
  runner.prefetch(first_look);
  const Minimum min = line_minimum(objective, x0, spacing, reach, lo, hi, settings.refit);
  if (!std::isfinite(min.value)) return std::nullopt;
  auto [fitted, fitted_values] = variant_at(min.x);
  Refit r;
  r.mechanism = m.name();
  for (const auto& p : params) r.names.push_back(p.name);
  r.values = fitted_values;
  r.seeds = seeds;
  r.chi2_before = chi_square(before);
  const bool on_all = objective_on.size() == before.size();
  r.chi2_after = on_all ? min.value : chi2_on(before, tests, min.x);
  if (!on_all)
    for (const Residual& k : objective_on) r.objective.push_back(k.key);
  r.evaluations = min.evaluations;
  r.stopped_evaluations = stopped;
  r.converged = min.converged;
  for (const auto& [x, chi2] : min.samples) r.samples.emplace_back(variant_at(x).second[0], chi2);
  return std::pair{r, fitted};
}

// The ranking's candidate refitted on the refit's seeds, round where its amplitude puts it. With
// settings.refit_on_moved, on the features its step's signature moves that far; where the step
// moves none that far, on those it moves at the refit's start (the first look's middle, which is
// simulated on every test anyway while the objective is every feature): a step too small to stand
// out of the chaos says nothing about which features the mechanism answers to (stress-dependent
// friction's c1 of 0.15 on the tiny box, planted at 0.8).
std::optional<std::pair<Refit, dem::ModelVariant>> refit_mechanism(VariantRunner& runner, const dem::ModelVariant& base,
                                                    const FeatureTable& base_features, const dem::Mechanism& m,
                                                    const Signature* step_signature, double amplitude,
                                                    const std::vector<Residual>& before,
                                                    const std::vector<TestRequest>& tests,
                                                    const FeatureSettings& features, const DiagnosisSettings& settings) {
  const std::vector<double> values = step_values(m, base, settings.steps);
  // The amplitude's guess can be far off (the signature is linear in the strength, the effect need
  // not be: creep's guess was 5.6 times off), so the refit looks first at 4^-2 ... 4^2 times it. A
  // signature that explained nothing gives no guess: the scan is then round the step.
  const double scale = amplitude > 0 ? std::clamp(amplitude, 0.05, 20.0) : 1.0;
  const double guess = std::log(values[0]) + std::log(scale) / m.parameters(base).front().strength_exponent;
  std::vector<Residual> objective_on = before;
  bool at_start = false;
  if (settings.refit_on_moved > 0 && step_signature) {
    objective_on = moved_by(before, *step_signature, settings.refit_on_moved);
    if (objective_on.size() == before.size()) {
      try {
        const dem::ModelVariant at_guess = with_main_at(base, m, values, guess).first;
        const FeatureTable f = feature_table(runner.run_all(at_guess, tests, settings.seeds), features);
        objective_on = moved_by(before, signature(m.name(), 1, before, base_features, f), settings.refit_on_moved);
        at_start = objective_on.size() < before.size();
      } catch (const SimulationFailed&) {
        // the refit's first look meets the same stop and counts it as the worst
      }
    }
  }
  auto refit = refit_along(runner, base, m, values, guess, std::log(4.0), 2, before, objective_on, tests,
                           settings.seeds, features, settings);
  if (refit) refit->first.objective_at_start = at_start;
  return refit;
}

// The finding's main parameter estimated again on the refit's and the held-out seeds together,
// once the held-out seeds have confirmed it: they chose the mechanism, and with twice the
// specimens its value depends less on which ones the refit saw (contact creep's time on the tiny
// box: 0.345 s from seeds 1-4, 0.141 s from seeds 5-8, 0.25 s planted). A first look at half and
// twice the refit's value, on the features the refit's objective had.
std::optional<std::pair<Refit, dem::ModelVariant>> final_on_every_seed(
    VariantRunner& runner, const dem::ModelVariant& base, const Refit& refit, const std::vector<Residual>& before,
    const std::vector<TestRequest>& tests, const FeatureSettings& features, const DiagnosisSettings& settings) {
  std::vector<Residual> objective_on;
  for (const Residual& k : before)
    if (refit.objective.empty() || std::count(refit.objective.begin(), refit.objective.end(), k.key))
      objective_on.push_back(k);
  const std::vector<std::uint64_t> seeds = every_seed(settings);
  auto final_fit = refit_along(runner, base, dem::find_mechanism(refit.mechanism), refit.values,
                               std::log(refit.values.front()), std::log(2.0), 1, before, objective_on, tests, seeds,
                               features, settings);
  if (final_fit) final_fit->first.objective_at_start = refit.objective_at_start;
  return final_fit;
}

using Refits = std::map<std::string, std::pair<Refit, dem::ModelVariant>>;

// The base and each refitted variant on the held-out seeds, against the recordings.
// `base_residuals` gets the unchanged model's residuals there, whose errors weigh later comparisons.
HeldOut held_out_of(VariantRunner& runner, const dem::ModelVariant& base, const Refits& refits,
                    const FeatureTable& measured, const std::vector<TestRequest>& tests,
                    const FeatureSettings& features, const DiagnosisSettings& settings,
                    std::vector<Residual>& base_residuals) {
  std::vector<std::vector<VariantRunner::Job>> all = {VariantRunner::jobs_of(base, tests, settings.held_out_seeds)};
  for (const auto& [name, refit] : refits) all.push_back(VariantRunner::jobs_of(refit.second, tests, settings.held_out_seeds));
  runner.prefetch(all);
  std::vector<Recording> base_runs;
  try {
    base_runs = runner.run_all(base, tests, settings.held_out_seeds);
  } catch (const SimulationFailed& e) {
    HeldOut h{settings.held_out_seeds, 0, 0, {}, false, ""};
    h.reason = std::string("on seeds the refit did not see, the unchanged model's simulations stopped: ") + e.what();
    return h;
  }
  base_residuals = residuals(measured, feature_table(base_runs, features), settings.residuals);
  const std::vector<Residual>& before = base_residuals;
  std::vector<HeldOutCandidate> candidates;
  for (const auto& [name, refit] : refits) {
    double chi2 = std::numeric_limits<double>::infinity();
    try {
      chi2 = chi_square_with_weights_of(before, feature_table(runner.run_all(refit.second, tests, settings.held_out_seeds), features));
    } catch (const SimulationFailed&) {
      // counts as the worst, as in the refit
    }
    candidates.push_back({name, 1, chi2, 0});
  }
  return judge_held_out(settings.held_out_seeds, chi_square(before), before.size(), candidates, settings.rank);
}

// The partners' joint refit must also beat the main refit on the held-out seeds, by more than the
// scatter; where it does not, the main refit stands.
void judge_partners_held_out(VariantRunner& runner, JointFit& joint, const HeldOut& held_out,
                             const std::vector<Residual>& held_out_before, const std::vector<TestRequest>& tests,
                             const FeatureSettings& features, const DiagnosisSettings& settings) {
  PartnerRefit& r = joint.refit;
  const auto main = std::find_if(held_out.candidates.begin(), held_out.candidates.end(),
                                 [&](const HeldOutCandidate& c) { return c.mechanism == r.mechanism; });
  if (main == held_out.candidates.end()) return;
  double chi2 = std::numeric_limits<double>::infinity();
  try {
    chi2 = chi_square_with_weights_of(held_out_before,
                                      feature_table(runner.run_all(joint.variant, tests, held_out.seeds), features));
  } catch (const SimulationFailed&) {
    // counts as the worst, as in the refit
  }
  r.held_out_main = main->chi2;
  r.held_out_joint = chi2;
  std::ostringstream why;
  why << std::setprecision(3) << "; on the held-out seeds " << main->chi2 << " alone, " << chi2 << " with "
      << (r.names.size() == 1 ? "it" : "them");
  r.reason += why.str();
  if (chi2 < main->chi2 - settings.refit.tolerance) return;
  r.kept = false;
  r.reason += ", not better by more than the scatter";
}

// Candidate `mechanism` first, the others in their order.
void put_first(Ranking& ranking, const std::string& mechanism) {
  auto& cs = ranking.candidates;
  const auto it = std::find_if(cs.begin(), cs.end(), [&](const Candidate& c) { return c.mechanism == mechanism; });
  std::rotate(cs.begin(), it, it + 1);
}

}  // namespace

std::vector<TestRequest> tests_of(const std::vector<Recording>& recordings) {
  std::set<double> loads;
  bool compression = false;
  for (std::size_t k = 0; k < recordings.size(); ++k) {
    const Recording& r = recordings[k];
    if (r.meta.test_kind == TestKind::compression) compression = true;
    else loads.insert(normal_load_of(r, "recording " + std::to_string(k + 1)));
  }
  std::vector<TestRequest> tests;
  if (compression) tests.push_back({TestKind::compression, 0, 0});
  for (double load : loads) tests.push_back({TestKind::shear, load, 0});
  return tests;
}

double CurveErrors::total() const {
  double sum = compression_path.value_or(0.0);
  for (const auto& [load, e] : dilation) sum += e;
  for (const auto& [load, e] : shear_force) sum += e;
  return sum;
}

nlohmann::json CurveErrors::to_json() const {
  nlohmann::json j = {{"total", total()}};
  if (compression_path) j["compression_path"] = *compression_path;
  for (const auto& [load, e] : dilation) j["dilation"][std::to_string(static_cast<int>(std::lround(load)))] = e;
  for (const auto& [load, e] : shear_force) j["shear_force"][std::to_string(static_cast<int>(std::lround(load)))] = e;
  return j;
}

CurveErrors curve_errors(const std::vector<Recording>& measured, const std::vector<Recording>& simulated) {
  CurveErrors e;
  for (const TestRequest& t : tests_of(measured)) {
    const std::vector<Recording> m = of_kind(measured, t.kind, t.normal_load), s = of_kind(simulated, t.kind, t.normal_load);
    if (m.empty() || s.empty()) continue;
    if (t.kind == TestKind::compression) {
      std::vector<ForcePathSeries> ms, ss;
      for (const Recording& r : m) ms.push_back(force_path_of(r, "recording"));
      for (const Recording& r : s) ss.push_back(force_path_of(r, "simulation"));
      const TimeShiftOptions options;
      const TimeShiftedMedian mm = time_shifted_median(ms, medoid_reference(ms, options.method), options);
      const TimeShiftedMedian sm = time_shifted_median(ss, medoid_reference(ss, options.method), options);
      e.compression_path = compare_compression({mm.time, mm.force, mm.path}, {sm.time, sm.force, sm.path}, options).path_error;
    } else {
      std::vector<ShearSeries> ms, ss;
      for (const Recording& r : m) ms.push_back(shear_series_of(r, "recording"));
      for (const Recording& r : s) ss.push_back(shear_series_of(r, "simulation"));
      const ShearMedian mm = shear_median(ms), sm = shear_median(ss);
      const std::vector<double> vm = dilation_of(mm.vertical_path), vs = dilation_of(sm.vertical_path);
      const ShearComparison c = compare_shear({mm.shear_path, vm, mm.shear_force}, {sm.shear_path, vs, sm.shear_force});
      e.dilation[t.normal_load] = c.dilation_error;
      e.shear_force[t.normal_load] = c.shear_force_error;
    }
  }
  return e;
}

Diagnosis diagnose(VariantRunner& runner, const dem::ModelVariant& given, const std::vector<Recording>& recordings,
                   const DiagnosisSettings& settings) {
  Diagnosis d;
  dem::ModelVariant base = given;
  if (!settings.start_fit.empty()) {
    StartFitResult start = fit_start(runner, given, recordings, settings.seeds, settings.start_fit,
                                     settings.residuals.floor_fraction);
    d.start_fit = start.fit;
    base = start.variant;
  }
  const std::vector<TestRequest> tests = tests_of(recordings);
  const FeatureSettings features = feature_settings(runner.study());
  const FeatureTable measured = feature_table(recordings, features);
  std::vector<const dem::Mechanism*> candidates;
  if (settings.mechanisms.empty()) {
    candidates = dem::registered_mechanisms();
  } else {
    for (const std::string& name : settings.mechanisms) candidates.push_back(&dem::find_mechanism(name));
  }
  std::vector<std::pair<const dem::Mechanism*, dem::ModelVariant>> steps;
  // The base's runs and every candidate's at its step, as one batch.
  std::vector<std::vector<VariantRunner::Job>> sensitivity = {VariantRunner::jobs_of(base, tests, settings.seeds)};
  for (const dem::Mechanism* m : candidates) {
    if (!m->applicable(base)) continue;
    dem::ModelVariant on = base;
    m->apply(on, step_values(*m, base, settings.steps));
    if (on == base) continue;  // already switched on at its typical values: nothing to learn
    sensitivity.push_back(VariantRunner::jobs_of(on, tests, settings.seeds));
    steps.emplace_back(m, std::move(on));
  }
  stage("the model as it stands and " + std::to_string(steps.size()) + " candidates at their steps, " +
        std::to_string(tests.size() * settings.seeds.size()) + " simulations each");
  runner.prefetch(sensitivity);
  const std::vector<Recording> base_runs = runner.run_all(base, tests, settings.seeds);
  const FeatureTable base_features = feature_table(base_runs, features);

  d.fitted = base;
  d.residuals = residuals(measured, base_features, settings.residuals);
  d.errors_before = curve_errors(recordings, base_runs);
  d.eq1_seeds = settings.seeds;

  std::vector<Signature> signatures;
  for (const auto& [m, on] : steps) {
    std::vector<Recording> runs;
    try {
      runs = runner.run_all(on, tests, settings.seeds);
    } catch (const SimulationFailed& e) {
      d.failed.push_back({m->name(), "sensitivity", e.what()});
      continue;
    }
    const FeatureTable f = feature_table(runs, features);
    // One parameter is fitted per candidate (the amplitude here, the main parameter in the refit; the
    // others stay at their steps), so the criterion charges one: counting the unfitted ones too put
    // contact yielding (sigma_max, beta) behind plate tilt on the HM model although it fitted better.
    signatures.push_back(signature(m->name(), 1, d.residuals, base_features, f));
  }
  d.ranking = rank(d.residuals, signatures, settings.rank);

  const auto outside = std::count_if(d.residuals.begin(), d.residuals.end(),
                                     [&](const Residual& r) { return std::abs(r.t) > settings.rank.t_threshold; });
  stage(std::to_string(outside) + " of " + std::to_string(d.residuals.size()) + " features outside the scatter" +
        (d.ranking.candidates.empty() ? "" : "; ranked first: " + d.ranking.candidates.front().mechanism));
  const bool mismatch = outside > 0;
  if (mismatch && settings.refit_enabled) {
    // The best-ranked candidate not yet refitted is refitted while fewer than refit_candidates
    // have been, and after that while it leads: the finding is always a refitted candidate. Then
    // the rest, while no refit has explained enough (refit_while_left).
    Refits refits;
    const auto least_left = [&] {
      double left = 1;
      for (const auto& [name, r] : refits) left = std::min(left, r.first.chi2_after / r.first.chi2_before);
      return left;
    };
    while (true) {
      const auto& cs = d.ranking.candidates;
      const auto first_unrefitted = [&](bool with_zero_amplitude) {
        return std::find_if(cs.begin(), cs.end(), [&](const Candidate& c) {
          return !c.refitted && (with_zero_amplitude || c.amplitude > 0);
        });
      };
      auto next = first_unrefitted(false);
      if (next == cs.end() || (refits.size() >= settings.refit_candidates && next != cs.begin())) {
        const bool further = settings.refit_while_left > 0 && refits.size() < settings.refit_max &&
                             least_left() > settings.refit_while_left;
        if (!further) break;
        next = first_unrefitted(true);
        if (next == cs.end()) break;
      }
      const auto k = static_cast<std::size_t>(next - cs.begin());
      const std::string name = next->mechanism;
      stage("refit " + std::to_string(refits.size() + 1) + ": " + name + ", ranked " + std::to_string(k + 1));
      const auto sig = std::find_if(signatures.begin(), signatures.end(),
                                    [&](const Signature& s) { return s.mechanism == name; });
      auto refit = refit_mechanism(runner, base, base_features, dem::find_mechanism(name),
                                   sig != signatures.end() ? &*sig : nullptr, next->amplitude, d.residuals, tests,
                                   features, settings);
      if (!refit) {
        d.failed.push_back({name, "refit", "every refit evaluation's simulations stopped"});
        drop_candidate(d.ranking, k, d.residuals, settings.rank);
        continue;
      }
      refits[name] = std::move(*refit);
      take_refitted(d.ranking, k, refits[name].first.chi2_after, d.residuals, settings.rank);
    }
    std::vector<Residual> held_out_before;
    if (d.ranking.finding && !settings.held_out_seeds.empty()) {
      // Held-out seeds cost a simulation of the base and of each refitted variant: a fraction of
      // one refit's dozen evaluations.
      stage("the model and its " + std::to_string(refits.size()) + " refits on the held-out seeds");
      d.held_out = held_out_of(runner, base, refits, measured, tests, features, settings, held_out_before);
      if (d.held_out->confirmed) {
        put_first(d.ranking, d.held_out->candidates.front().mechanism);
        d.ranking.reason += "; " + d.held_out->reason;
      } else {
        d.ranking.finding = false;
        d.ranking.reason = d.ranking.candidates.front().mechanism + " led on the refit's seeds, but " + d.held_out->reason;
      }
    }
    if (d.ranking.finding && refits.count(d.ranking.candidates.front().mechanism)) {
      const auto& [r, fitted] = refits.at(d.ranking.candidates.front().mechanism);
      d.refit = r;
      d.fitted = fitted;
      if (settings.refit_partners) {
        stage(r.mechanism + "'s partners");
        if (auto joint = refit_partners(runner, base, dem::find_mechanism(r.mechanism), r.values, r.chi2_after,
                                        d.residuals, tests, settings.seeds, features, settings.partners)) {
          if (joint->refit.kept && d.held_out)
            judge_partners_held_out(runner, *joint, *d.held_out, held_out_before, tests, features, settings);
          if (joint->refit.kept) d.fitted = joint->variant;
          d.partners = joint->refit;
        }
      }
      if (settings.final_on_every_seed && d.held_out && !(d.partners && d.partners->kept)) {
        stage(r.mechanism + " on every seed");
        if (auto final_fit = final_on_every_seed(runner, base, r, d.residuals, tests, features, settings)) {
          d.on_every_seed = final_fit->first;
          d.fitted = final_fit->second;
        }
      }
      for (const auto& [name, other] : refits)
        if (name != r.mechanism) d.alternatives.push_back(other.first);
      const std::vector<Recording> after = runner.run_all(d.fitted, tests, settings.seeds);
      d.residuals_after = on_keys(d.residuals, residuals(measured, feature_table(after, features), settings.residuals));
      // Eq. 1 compares medians, and on a small box a median of four specimens is itself a draw (contact
      // yielding's dilation at 1.2 kN went 2.90 -> 4.36 between two refitted values 50 % apart): where
      // held-out seeds were simulated, before and after are over all of them. The held-out judgement
      // (of the refit or of its partners) or the refit on every seed has made each of these runs.
      if (d.held_out) {
        d.eq1_seeds = every_seed(settings);
        d.errors_before = curve_errors(recordings, runner.run_all(base, tests, d.eq1_seeds));
        d.errors_after = curve_errors(recordings, runner.run_all(d.fitted, tests, d.eq1_seeds));
      } else {
        d.errors_after = curve_errors(recordings, after);
      }
    } else {
      for (const auto& [name, r] : refits) d.alternatives.push_back(r.first);
    }
  }
  d.words = in_words(d.residuals, d.ranking, 6, settings.rank.t_threshold);
  d.simulations = runner.simulations();
  d.cache_hits = runner.cache_hits();
  return d;
}

nlohmann::json Diagnosis::to_json() const {
  nlohmann::json j;
  if (start_fit) j["start_fit"] = start_fit->to_json();
  j["residuals"] = residuals_json(residuals);
  j["null_chi2"] = ranking.null_chi2;
  j["finding"] = ranking.finding;
  j["reason"] = ranking.reason;
  j["ranking"] = nlohmann::json::array();
  for (const Candidate& c : ranking.candidates)
    j["ranking"].push_back({{"mechanism", c.mechanism},
                            {"parameters", c.parameters},
                            {"amplitude", c.amplitude},
                            {"explained", c.explained},
                            {"chi2", c.chi2},
                            {"criterion", c.criterion},
                            {"refitted", c.refitted}});
  j["failed"] = nlohmann::json::array();
  for (const FailedCandidate& f : failed)
    j["failed"].push_back({{"mechanism", f.mechanism}, {"stage", f.stage}, {"error", f.error}});
  j["words"] = words;
  j["errors_before"] = errors_before.to_json();
  j["eq1_seeds"] = eq1_seeds;
  if (refit) {
    j["refit"] = refit_json(*refit);
    j["residuals_after"] = residuals_json(residuals_after);
  }
  for (const Refit& r : alternatives) j["alternatives"].push_back(refit_json(r));
  if (held_out) j["held_out"] = held_out->to_json();
  if (on_every_seed) j["on_every_seed"] = refit_json(*on_every_seed);
  if (partners) j["partners"] = partners->to_json();
  if (errors_after) j["errors_after"] = errors_after->to_json();
  j["fitted_variant"] = fitted.to_json();
  j["simulations"] = simulations;
  j["cache_hits"] = cache_hits;
  return j;
}

std::string Diagnosis::lead() const { return (start_fit ? start_fit->sentence() + "\n\n" : std::string()) + words; }

std::string Diagnosis::markdown() const {
  std::ostringstream md;
  md << std::setprecision(3);
  md << "## Discrepancy diagnosis\n\n";
  md << lead() << "\n";
  md << "| candidate | parameters | explains | criterion (null " << ranking.null_chi2 << ") |\n|---|---|---|---|\n";
  for (const Candidate& c : ranking.candidates)
    md << "| " << c.mechanism << (c.refitted ? " (refitted)" : "") << " | " << c.parameters << " | "
       << 100 * c.explained << " % | " << c.criterion << " |\n";
  if (!failed.empty()) {
    md << "\nLeft out of the ranking, their simulations stopped:\n";
    for (const FailedCandidate& f : failed) md << "- " << f.mechanism << " (" << f.stage << "): " << f.error << "\n";
  }
  md << "\n| Eq. 1 error, medians over seeds";
  for (std::uint64_t seed : eq1_seeds) md << " " << seed;
  md << " | before | after |\n|---|---|---|\n";
  auto row = [&](const std::string& what, double before, std::optional<double> after) {
    md << "| " << what << " | " << before << " | ";
    if (after) md << *after;
    else md << "-";
    md << " |\n";
  };
  if (errors_before.compression_path)
    row("compression path", *errors_before.compression_path,
        errors_after ? errors_after->compression_path : std::optional<double>{});
  auto kn = [](double load) {
    std::ostringstream out;
    out << std::setprecision(3) << load / 1e3 << " kN";
    return out.str();
  };
  for (const auto& [load, e] : errors_before.dilation)
    row("dilation at " + kn(load), e,
        errors_after ? std::optional<double>{errors_after->dilation.at(load)} : std::nullopt);
  for (const auto& [load, e] : errors_before.shear_force)
    row("shear force at " + kn(load), e,
        errors_after ? std::optional<double>{errors_after->shear_force.at(load)} : std::nullopt);
  auto refit_line = [&](const char* what, const Refit& r) {
    md << "\n" << what << " " << r.mechanism << " on seeds";
    for (std::uint64_t seed : r.seeds) md << " " << seed;
    md << ":";
    for (std::size_t k = 0; k < r.names.size(); ++k) md << " " << r.names[k] << " = " << r.values[k];
    md << " (SI); chi-square " << r.chi2_before << " -> " << r.chi2_after << " in " << r.evaluations << " evaluations";
    if (r.stopped_evaluations > 0) md << ", " << r.stopped_evaluations << " of them stopped (counted as worst)";
    if (!r.samples.empty()) {
      md << "; " << (r.names.empty() ? "value" : r.names.front()) << " (chi-square"
         << (r.objective.empty() ? ""
             : " on the " + std::to_string(r.objective.size()) + " features " +
                   (r.objective_at_start ? "it moves where the refit starts (its step moved none)" : "its signature moves"))
         << "):";
      for (const auto& [value, chi2] : r.samples) md << " " << value << " (" << chi2 << ")";
    }
    md << ".\n";
  };
  if (refit) refit_line("Refit of", *refit);
  if (partners) md << "\n" << partners->sentence() << "\n";
  if (on_every_seed) refit_line("Confirmed on the held-out seeds, then refitted on every seed:", *on_every_seed);
  for (const Refit& r : alternatives) refit_line(refit ? "Also refitted, ranked lower:" : "Refitted, not a finding:", r);
  if (held_out) {
    md << "\nHeld out: " << held_out->reason << ".\n\n| candidate | held-out chi-square | criterion |\n|---|---|---|\n";
    md << "| unchanged | " << held_out->null_chi2 << " | " << held_out->null_chi2 << " |\n";
    for (const HeldOutCandidate& c : held_out->candidates)
      md << "| " << c.mechanism << " | " << c.chi2 << " | " << c.criterion << " |\n";
  }
  return md.str();
}

}  // namespace ballast::analysis::diagnosis
