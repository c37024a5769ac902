// Plans the whole surrogate set (which test gets which stiffness, initial path, friction and so
// on) and writes it in the text dialect the parser reads.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>

#include "ballast/atomic_file.h"
#include "ballast/data/error.h"
#include "ballast/data/progress.h"
#include "ballast/data/random.h"
#include "ballast/data/surrogate.h"

namespace ballast::data {

namespace {

// n values with exactly the given minimum, median and maximum, the rest uniform in between; sorted.
std::vector<double> spread_with_median(double lo, double median, double hi, int n, Rng& rng) {
  if (n < 3) throw DataError("surrogate: at least three tests are needed to span a range with a median");
  std::vector<double> v(static_cast<std::size_t>(n));
  const int mid_lo = (n - 1) / 2, mid_hi = n / 2;
  for (int i = 0; i < n; ++i) {
    if (i == 0) v[i] = lo;
    else if (i == n - 1) v[i] = hi;
    else if (i == mid_lo || i == mid_hi) v[i] = median;
    else v[i] = i < mid_lo ? rng.uniform(lo, median) : rng.uniform(median, hi);
  }
  std::sort(v.begin(), v.end());
  return v;
}

// Factors 1 - d .. 1 + d in equal steps (median 1) in random order: repeat-to-repeat scatter whose
// pointwise median is the target curve itself.
std::vector<double> scatter_factors(int n, double d, Rng& rng) {
  std::vector<double> f(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) f[i] = n == 1 ? 1.0 : 1 - d + 2 * d * i / (n - 1);
  rng.shuffle(f);
  return f;
}

// Positions 0..n-1 ordered by their distance from the middle (the median's position first), ties
// in random order.
std::vector<std::size_t> middle_out(std::size_t n, Rng& rng) {
  std::vector<std::size_t> order(n);
  std::vector<double> tie(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i, tie[i] = rng.uniform();
  const double mid = double(n - 1) / 2;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double da = std::abs(double(a) - mid), db = std::abs(double(b) - mid);
    return da != db ? da < db : tie[a] < tie[b];
  });
  return order;
}

std::string kn_label(double newtons) {
  char s[32];
  std::snprintf(s, sizeof s, "%gkN", newtons / 1e3);
  return s;
}

void plan_compression(const BallastTargets& b, int n, std::uint64_t seed, const SurrogateKnobs& k,
                      std::vector<CompressionPlan>& out) {
  Rng rng(derive_seed(seed, b.name + "/compression-plan"));
  // Initial paths spread over the range, one per test, in random order.
  std::vector<double> initial(static_cast<std::size_t>(n));
  const double step = (k.initial_path[1] - k.initial_path[0]) / (n - 1);
  for (int i = 0; i < n; ++i)
    initial[i] = std::clamp(k.initial_path[0] + step * (i + rng.uniform(-0.3, 0.3)), k.initial_path[0], k.initial_path[1]);
  rng.shuffle(initial);
  const std::vector<double> stiffness = spread_with_median(b.b_min, b.b_median, b.b_max, n, rng);
  const std::vector<double> settlement = spread_with_median(b.settlement_per_cycle * (1 - k.settlement_spread),
                                                            b.settlement_per_cycle,
                                                            b.settlement_per_cycle * (1 + k.settlement_spread), n, rng);
  // Stiffness follows the initial path from the middle out: the test with the median initial path
  // gets the median B, its neighbours in initial path the B values next to the median, and so on. A
  // median over aligned paths follows the test(s) in the middle of the initial paths, so the median
  // curve keeps the published slope. Settlement is random apart from the median test's.
  std::vector<std::size_t> by_initial(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < by_initial.size(); ++i) by_initial[i] = i;
  std::sort(by_initial.begin(), by_initial.end(), [&](std::size_t a, std::size_t c) { return initial[a] < initial[c]; });
  const std::vector<std::size_t> test_order = middle_out(std::size_t(n), rng), slot_order = middle_out(std::size_t(n), rng);
  std::vector<std::size_t> stiffness_slot(static_cast<std::size_t>(n)), settlement_slot(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < test_order.size(); ++k) stiffness_slot[by_initial[test_order[k]]] = slot_order[k];
  std::vector<std::size_t> shuffled(slot_order.begin() + 1, slot_order.end());
  rng.shuffle(shuffled);
  settlement_slot[by_initial[test_order[0]]] = slot_order[0];
  for (std::size_t k = 1; k < test_order.size(); ++k) settlement_slot[by_initial[test_order[k]]] = shuffled[k - 1];
  for (int i = 0; i < n; ++i) {
    CompressionPlan p;
    p.ballast = b.name;
    p.repeat = i + 1;
    p.seed = derive_seed(seed, b.name + "/compression/" + std::to_string(i + 1));
    p.initial_path = initial[i];
    p.stiffness = p.target_stiffness = stiffness[stiffness_slot[i]];
    p.settlement = settlement[settlement_slot[i]];
    p.tilt_per_path = rng.uniform(0, k.tilt_per_path);
    p.tilt_direction = rng.uniform(0, 2 * std::numbers::pi);
    out.push_back(p);
  }
}

void plan_shear(const BallastTargets& b, const ShearProgramme& programme, int repeats, std::uint64_t seed,
                const SurrogateKnobs& k, std::vector<ShearPlan>& out) {
  Rng rng(derive_seed(seed, b.name + "/shear-plan"));
  const std::size_t first = out.size();
  for (double load : programme.normal_loads) {
    const auto phi = b.friction_angle.find(load), psi = b.dilation_angle.find(load);
    if (phi == b.friction_angle.end() || psi == b.dilation_angle.end())
      throw DataError("surrogate targets for " + b.name + " give no friction or dilation angle at " + kn_label(load));
    const std::vector<double> friction = scatter_factors(repeats, k.friction_spread, rng);
    const std::vector<double> dilation = scatter_factors(repeats, k.dilation_spread, rng);
    for (int r = 0; r < repeats; ++r) {
      ShearPlan p;
      p.ballast = b.name;
      p.repeat = r + 1;
      p.seed = derive_seed(seed, b.name + "/shear/" + kn_label(load) + "/" + std::to_string(r + 1));
      p.normal_load = load;
      p.tan_friction = std::tan(phi->second) * friction[r];
      p.tan_dilation = std::tan(psi->second) * dilation[r];
      p.contraction = (k.contraction_base + k.contraction_per_load * load) * rng.uniform(0.8, 1.2);
      p.stop_path = programme.path;
      p.tilt_direction = rng.normal(0, 0.25);
      out.push_back(p);
    }
  }
  // Some tests end early because the plate tilts too much (Sect. 2.2); they still pass 25 mm.
  std::vector<std::size_t> order;
  for (std::size_t i = first; i < out.size(); ++i) order.push_back(i);
  rng.shuffle(order);
  for (std::size_t j = 0; j < order.size(); ++j) {
    ShearPlan& p = out[order[j]];
    const bool stopped = int(j) < k.stopped_shear_tests;
    if (stopped) p.stop_path = std::min(programme.path, rng.uniform(25.5e-3, 29.5e-3));
    const double reach = stopped ? p.stop_path : rng.uniform(1.1, 1.6) * programme.path;
    p.tilt_rate = k.tilt_limit / reach;
  }
}

std::string decimal_comma(double v, int decimals) {
  char s[48];
  std::snprintf(s, sizeof s, "%.*f", decimals, v);
  std::string out(s);
  if (out.find_first_not_of("-0.") == std::string::npos) out = out.substr(out[0] == '-' ? 1 : 0);  // no "-0,000"
  std::replace(out.begin(), out.end(), '.', ',');
  return out;
}

std::string preamble(const std::string& title, std::uint64_t seed, std::uint64_t set_seed, const nlohmann::json& construction,
                     const std::string& code_version) {
  return "# source: surrogate\n"
         "# note: surrogate: constructed, not measured (see data/README.md); set seed " + std::to_string(set_seed) + "\n"
         "# seed: " + std::to_string(seed) + "\n"
         "# construction: " + construction.dump() + "\n"
         "# generator: make-surrogate " + code_version + "\n"
         "Versuch: " + title + "\n";
}

std::string sensor_cells(const SensorSeries& s, std::size_t i) {
  std::string row;
  for (int k = 0; k < 4; ++k) {
    row += ';';
    row += decimal_comma(s.sensors[k][i] * 1e3, 4);
  }
  return row;
}

std::string compression_text(const CompressionPlan& p, const SensorSeries& s, const SurrogateRequest& r) {
  const nlohmann::json construction = {{"B_kN_per_mm", p.target_stiffness / 1e6}, {"stiffness_kN_per_mm", p.stiffness / 1e6},
                                       {"initial_path_mm", p.initial_path * 1e3},
                                       {"settlement_mm_per_cycle", p.settlement * 1e3}};
  std::string text = preamble("Druckversuch " + p.ballast + " " + std::to_string(p.repeat), p.seed, r.seed, construction,
                              r.code_version);
  text += "Zeit [s];Kraft [kN];Wegaufnehmer 1 [mm];Wegaufnehmer 2 [mm];Wegaufnehmer 3 [mm];Wegaufnehmer 4 [mm]\n";
  for (std::size_t i = 0; i < s.time.size(); ++i)
    text += decimal_comma(s.time[i], 1) + ";" + decimal_comma(s.normal_force[i] / 1e3, 3) + sensor_cells(s, i) + "\n";
  return text;
}

std::string shear_text(const ShearPlan& p, const SensorSeries& s, const SurrogateRequest& r) {
  const nlohmann::json construction = {{"friction_angle_deg", std::atan(p.tan_friction) * 180 / std::numbers::pi},
                                       {"dilation_angle_deg", std::atan(p.tan_dilation) * 180 / std::numbers::pi},
                                       {"contraction_mm", p.contraction * 1e3}, {"stop_path_mm", p.stop_path * 1e3}};
  std::string text = preamble("Scherversuch " + p.ballast + " " + kn_label(p.normal_load) + " " + std::to_string(p.repeat),
                              p.seed, r.seed, construction, r.code_version);
  text += "Zeit [s];Normalkraft [kN];Scherkraft [kN];Scherweg [mm];Wegaufnehmer 1 [mm];Wegaufnehmer 2 [mm];"
          "Wegaufnehmer 3 [mm];Wegaufnehmer 4 [mm]\n";
  for (std::size_t i = 0; i < s.time.size(); ++i)
    text += decimal_comma(s.time[i], 1) + ";" + decimal_comma(s.normal_force[i] / 1e3, 3) + ";" +
            decimal_comma(s.shear_force[i] / 1e3, 3) + ";" + decimal_comma(s.shear_path[i] * 1e3, 3) + sensor_cells(s, i) + "\n";
  return text;
}

std::vector<ColumnSpec> sensor_columns() {
  std::vector<ColumnSpec> c;
  const Quantity q[4] = {Quantity::sensor_1, Quantity::sensor_2, Quantity::sensor_3, Quantity::sensor_4};
  for (int i = 0; i < 4; ++i) c.push_back({{"Wegaufnehmer " + std::to_string(i + 1)}, std::nullopt, q[i], "mm", 1.0});
  return c;
}

}  // namespace

SurrogatePlans plan_surrogate_set(const SurrogateTargets& targets, const ShearProgramme& shear, std::uint64_t seed,
                                  const SurrogateKnobs& knobs) {
  SurrogatePlans plans;
  for (const BallastTargets& b : targets.ballasts) {
    plan_compression(b, targets.compression_tests, seed, knobs, plans.compression);
    plan_shear(b, shear, targets.shear_repeats, seed, knobs, plans.shear);
  }
  return plans;
}

Manifest write_surrogate_set(const SurrogateRequest& r, const std::filesystem::path& dir, std::ostream* progress) {
  const SurrogatePlans plans = plan_surrogate_set(r.targets, r.shear, r.seed, r.knobs);
  Manifest m;
  m.file = dir / "manifest.json";
  m.root_relative = ".";
  m.root = dir;
  m.sensor_positions = r.sensor_positions;
  Layout compression{"surrogate-compression", {{{"Zeit"}, std::nullopt, Quantity::time, "s", 1.0},
                                               {{"Kraft"}, std::nullopt, Quantity::normal_force, "kN", 1.0}}};
  Layout shear{"surrogate-shear", {{{"Zeit"}, std::nullopt, Quantity::time, "s", 1.0},
                                   {{"Normalkraft"}, std::nullopt, Quantity::normal_force, "kN", 1.0},
                                   {{"Scherkraft"}, std::nullopt, Quantity::shear_force, "kN", 1.0},
                                   {{"Scherweg"}, std::nullopt, Quantity::shear_path, "mm", 1.0}}};
  for (auto* l : {&compression, &shear})
    for (ColumnSpec& c : sensor_columns()) l->columns.push_back(c);
  m.layouts = {{compression.name, compression}, {shear.name, shear}};

  const std::string note = "surrogate: constructed, not measured";
  ProgressBar bar(progress, "make-surrogate");
  const std::size_t total = plans.compression.size() + plans.shear.size();
  std::size_t done = 0;
  for (const CompressionPlan& planned : plans.compression) {
    const CompressionPlan p = calibrate_stiffness(planned, r.compression, r.knobs, r.sensor_positions, r.targets.sample_interval);
    char name[96];
    std::snprintf(name, sizeof name, "%s-compression-%02d.csv", p.ballast.c_str(), p.repeat);
    const SensorSeries s = simulate_compression(p, r.compression, r.knobs, r.sensor_positions, r.targets.sample_interval);
    write_text_atomically(dir / name, compression_text(p, s, r));
    m.files.push_back({name, Source::surrogate, p.ballast, TestKind::compression, 0.0, p.repeat, compression.name, note});
    bar.update(++done, total);
  }
  for (const ShearPlan& p : plans.shear) {
    const std::string name = p.ballast + "-shear-" + kn_label(p.normal_load) + "-" + std::to_string(p.repeat) + ".csv";
    const SensorSeries s = simulate_shear(p, r.shear, r.knobs, r.sensor_positions, r.targets.sample_interval);
    write_text_atomically(dir / name, shear_text(p, s, r));
    m.files.push_back({name, Source::surrogate, p.ballast, TestKind::shear, p.normal_load, p.repeat, shear.name, note});
    bar.update(++done, total);
  }
  bar.finish();
  write_text_atomically(m.file, to_json(m).dump(2) + "\n");
  return m;
}

}  // namespace ballast::data
