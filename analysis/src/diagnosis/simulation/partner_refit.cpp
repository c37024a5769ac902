#include "ballast/analysis/diagnosis/partner_refit.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "ballast/analysis/diagnosis/attribution.h"

namespace ballast::analysis::diagnosis {
namespace {

// One coordinate of the joint refit: a parameter of the mechanism (own >= 0, its index) or of the
// model (the variant's ballast).
struct Slot {
  std::string name;
  int own = -1;
  const dem::ModelParameter* model = nullptr;
  double lo = 0, hi = 0, value = 0;
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::vector<Slot> slots_of(const dem::Mechanism& m, const dem::ModelVariant& base, std::span<const double> values) {
  const std::vector<dem::MechanismParameter> params = m.parameters(base);
  std::vector<Slot> slots{{params[0].name, 0, nullptr, params[0].lo, params[0].hi, values[0]}};
  for (const std::string& name : m.partners()) {
    const auto own = std::find_if(params.begin(), params.end(), [&](const auto& p) { return p.name == name; });
    Slot s{name};
    if (own != params.end()) {
      s.own = static_cast<int>(own - params.begin());
      s.lo = own->lo;
      s.hi = own->hi;
      s.value = values[static_cast<std::size_t>(s.own)];
    } else {
      s.model = &dem::find_model_parameter(name);
      s.lo = s.model->lo;
      s.hi = s.model->hi;
      s.value = base.ballast.*(s.model->field);
    }
    if (s.value > 0) slots.push_back(s);  // a logarithm needs somewhere to start
  }
  return slots;
}

}  // namespace

nlohmann::json PartnerRefit::to_json() const {
  nlohmann::json before_j, after_j;
  for (std::size_t k = 0; k < names.size(); ++k) {
    before_j[names[k]] = before[k];
    after_j[names[k]] = after[k];
  }
  nlohmann::json j = {{"mechanism", mechanism},  {"main", {{main_name, {{"before", main_before}, {"after", main_after}}}}},
                      {"before", before_j},       {"after", after_j},
                      {"chi2_main", chi2_main},   {"chi2_joint", chi2_joint},
                      {"evaluations", evaluations}, {"sweeps", sweeps},
                      {"kept", kept},             {"reason", reason}};
  if (held_out_main) j["held_out_main"] = *held_out_main;
  if (held_out_joint) j["held_out_joint"] = *held_out_joint;
  return j;
}

std::string PartnerRefit::sentence() const {
  std::ostringstream s;
  s << std::setprecision(3) << "Refitted together with " << mechanism << "'s " << main_name << ":";
  for (std::size_t k = 0; k < names.size(); ++k)
    s << (k ? ", " : " ") << names[k] << " " << before[k] << " -> " << after[k];
  s << "; " << main_name << " " << main_before << " -> " << main_after << " (SI); chi-square " << chi2_main << " -> "
    << chi2_joint << " in " << evaluations << " evaluations; " << (kept ? "kept" : "not kept") << ": " << reason << ".";
  return s.str();
}

std::optional<JointFit> refit_partners(VariantRunner& runner, const dem::ModelVariant& base, const dem::Mechanism& m,
                                       std::span<const double> values, double chi2_main,
                                       const std::vector<Residual>& before, const std::vector<TestRequest>& tests,
                                       const std::vector<std::uint64_t>& seeds, const FeatureSettings& features,
                                       const DescentSettings& settings) {
  const std::vector<Slot> slots = slots_of(m, base, values);
  if (slots.size() < 2) return std::nullopt;
  const std::vector<double> own_values(values.begin(), values.end());
  // The main parameter last: it has just been refitted where the partners stand.
  std::vector<std::size_t> order;
  for (std::size_t k = 1; k < slots.size(); ++k) order.push_back(k);
  order.push_back(0);

  // exp(log(x)) need not give x back, and a chaotic specimen tells an ulp apart: a coordinate at
  // its start takes its start value itself.
  const auto value_at = [&](std::size_t c, double log_x) {
    const double start = slots[order[c]].value;
    return log_x == std::log(start) ? start : std::exp(log_x);
  };
  const auto variant_at = [&](const std::vector<double>& log_x) {
    dem::ModelVariant on = base;
    std::vector<double> v = own_values;
    for (std::size_t c = 0; c < order.size(); ++c) {
      const Slot& s = slots[order[c]];
      const double x = value_at(c, log_x[c]);
      if (s.model) on.ballast.*(s.model->field) = x;
      else v[static_cast<std::size_t>(s.own)] = x;
    }
    m.apply(on, v);  // ConfigError where the values do not go together (sigma_max above a lowered E*)
    return on;
  };
  const auto objective = [&](const std::vector<double>& log_x) {
    try {
      return chi_square_with_weights_of(before, feature_table(runner.run_all(variant_at(log_x), tests, seeds), features));
    } catch (const SimulationFailed&) {
      return kInfinity;
    } catch (const ConfigError&) {
      return kInfinity;
    }
  };
  std::vector<Coordinate> coordinates;
  for (std::size_t k : order) {
    const Slot& s = slots[k];
    coordinates.push_back({std::log(s.value), std::log(2.0), std::log(std::max(s.lo, 1e-300)), std::log(s.hi)});
  }
  const DescentMinimum min = coordinate_descent(objective, coordinates, settings);

  JointFit fit;
  PartnerRefit& r = fit.refit;
  r.mechanism = m.name();
  r.main_name = slots[0].name;
  r.main_before = slots[0].value;
  r.main_after = value_at(min.x.size() - 1, min.x.back());
  for (std::size_t c = 0; c + 1 < order.size(); ++c) {
    r.names.push_back(slots[order[c]].name);
    r.before.push_back(slots[order[c]].value);
    r.after.push_back(value_at(c, min.x[c]));
  }
  // The descent starts at the main refit's own point, so it cannot end above it (the simulations
  // are deterministic: from the cache or run again, that point gives chi2_main).
  r.chi2_main = chi2_main;
  r.chi2_joint = min.value;
  r.evaluations = min.evaluations;
  r.sweeps = min.sweeps;
  const std::size_t n = before.size();
  const double joint = criterion(r.chi2_joint, 1 + r.names.size(), n), alone = criterion(chi2_main, 1, n);
  r.kept = joint < alone;
  std::ostringstream why;
  why << std::setprecision(3) << "criterion " << alone << " alone, " << joint << " with " << r.names.size()
      << (r.names.size() == 1 ? " partner" : " partners") << " (BIC over " << n << " features)";
  r.reason = why.str();
  fit.variant = variant_at(min.x);
  return fit;
}

}  // namespace ballast::analysis::diagnosis
