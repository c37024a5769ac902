#include "ballast/analysis/diagnosis/concealed.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>
#include <sstream>

#include "ballast/atomic_file.h"

namespace ballast::analysis::diagnosis {
namespace {

std::string file_name(const dem::ModelVariant& v, const TestRequest& t, int repeat) {
  std::ostringstream s;
  s << v.ballast.name << "-" << to_string(t.kind);
  if (t.kind == TestKind::shear) s << "-" << std::lround(t.normal_load) << "N";
  s << "-" << std::setw(2) << std::setfill('0') << repeat << ".h5";
  return s.str();
}

void add_noise(Recording& r, const char* name, double sd, std::mt19937_64& rng) {
  if (!r.has(name) || !(sd > 0)) return;
  std::normal_distribution<double> noise(0.0, sd);
  std::vector<double> v = r.values(name);
  for (double& x : v) x += noise(rng);
  r.set(name, r.channel(name).unit, std::move(v));
}

// The plate's tilt as four noisy position sensors give it: each sensor deviates by twice the
// deviation of their mean, and the slope of the plane through sensors at +-a along an axis by that
// over 2 a; the angle is the size of the two slopes, so the noise lifts it even where the plate is
// level (the features take differences for that reason).
void add_tilt_noise(Recording& r, double path_noise, double sensor_offset, std::mt19937_64& rng) {
  if (!r.has(channel::plate_tilt) || !(path_noise > 0)) return;
  std::normal_distribution<double> noise(0.0, path_noise / sensor_offset);
  std::vector<double> v = r.values(channel::plate_tilt);
  for (double& x : v) {
    const double along = x + noise(rng);
    x = std::hypot(along, noise(rng));
  }
  r.set(channel::plate_tilt, r.channel(channel::plate_tilt).unit, std::move(v));
}

void write_json(const std::filesystem::path& path, const nlohmann::json& j) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  });
}

// Each curve's Eq. 1 error by a name, to compare errors of the same tests curve by curve.
std::map<std::string, double> by_curve(const CurveErrors& e) {
  std::map<std::string, double> out;
  if (e.compression_path) out["compression path"] = *e.compression_path;
  for (const auto& [load, v] : e.dilation) out["dilation " + std::to_string(load)] = v;
  for (const auto& [load, v] : e.shear_force) out["shear force " + std::to_string(load)] = v;
  return out;
}

}  // namespace

void make_concealed(VariantRunner& runner, const dem::ModelVariant& base, const ConcealedCase& c,
                    const ConcealmentNoise& noise, const std::vector<TestRequest>& tests,
                    const std::filesystem::path& dir, const std::filesystem::path& truth_file) {
  dem::ModelVariant planted = base;
  nlohmann::json truth = {{"case", c.name}, {"mechanism", nullptr}};
  if (!c.mechanism.empty()) {
    dem::apply_mechanisms(planted, {{c.mechanism, c.parameters}}, "concealed case '" + c.name + "'");
    const dem::Mechanism& m = dem::find_mechanism(c.mechanism);
    const auto params = m.parameters(base);
    std::vector<double> values = dem::typical_values(m, base);
    for (std::size_t k = 0; k < params.size(); ++k)
      if (c.parameters.contains(params[k].name))
        values[k] = dem::parse_parameter(c.parameters.at(params[k].name), params[k].dimension, params[k].name);
    truth["mechanism"] = c.mechanism;
    truth["main_parameter"] = params.front().name;
    for (std::size_t k = 0; k < params.size(); ++k) truth["parameters"][params[k].name] = values[k];
  }
  std::filesystem::create_directories(dir);
  const Study& study = runner.study();
  const double top = *std::max_element(study.compression.levels.begin(), study.compression.levels.end());
  nlohmann::json index = {{"source", "surrogate"}, {"files", nlohmann::json::object()}};
  std::mt19937_64 rng(noise.noise_seed);
  // The tilt's noise draws from a stream of its own, so that recording the tilt left every other
  // channel's noise and the operator's jitter as they were.
  std::seed_seq tilt_seed{noise.noise_seed, std::uint64_t{1}};
  std::mt19937_64 tilt_rng(tilt_seed);
  std::normal_distribution<double> level(1.0, noise.level_jitter);
  std::uniform_real_distribution<double> hold(1.0 - noise.hold_jitter, 1.0 + noise.hold_jitter);
  for (const TestRequest& nominal : tests) {
    for (std::size_t k = 0; k < noise.seeds.size(); ++k) {
      Study programme = study;  // the operator's hand on the valve, different every test
      for (double& l : programme.compression.levels) l *= level(rng);
      const double h = hold(rng);
      programme.compression.hold *= h;
      programme.compression.long_hold *= h;
      programme.shear.consolidation_hold *= h;
      TestRequest t = nominal;
      t.seed = noise.seeds[k];
      if (t.kind == TestKind::shear) t.load_factor = level(rng);
      Recording r = runner.run(planted, t, programme);
      add_noise(r, channel::normal_force, noise.force_noise * top, rng);
      add_noise(r, channel::vertical_path, noise.path_noise, rng);
      add_noise(r, channel::shear_force, noise.force_noise * top, rng);
      add_tilt_noise(r, noise.path_noise, study.specimen.box.length / 3, tilt_rng);
      const int repeat = static_cast<int>(k + 1);
      r.meta = RecordingMeta{};
      r.meta.source = Source::surrogate;
      r.meta.ballast = base.ballast.name;
      r.meta.test_kind = nominal.kind;
      r.meta.normal_load = nominal.normal_load;
      r.meta.repeat = repeat;
      r.meta.note = "concealed benchmark recording: constructed by simulation, not measured";
      const std::string name = file_name(base, nominal, repeat);
      write_hdf5(r, dir / name);
      index["files"][name] = {{"ballast", r.meta.ballast}, {"test_kind", to_string(r.meta.test_kind)},
                              {"normal_load", r.meta.normal_load}, {"repeat", repeat}, {"source", "surrogate"}};
    }
  }
  write_json(dir / "index.json", index);
  write_json(truth_file, truth);
}

std::vector<Recording> read_recordings(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".h5") files.push_back(e.path());
  if (files.empty()) throw SchemaError(dir.string() + ": no .h5 recordings");
  std::sort(files.begin(), files.end());
  std::vector<Recording> out;
  for (const auto& f : files) out.push_back(read_hdf5(f));
  return out;
}

nlohmann::json Score::to_json() const {
  nlohmann::json j = {{"null_case", null_case}, {"ranked_first", ranked_first}, {"pass", pass}, {"summary", summary}};
  if (parameter_error) j["parameter_error"] = *parameter_error;
  if (error_reduction) j["error_reduction"] = *error_reduction;
  if (reducible_reduction) j["reducible_reduction"] = *reducible_reduction;
  return j;
}

Score score(const Diagnosis& d, const nlohmann::json& truth, const std::optional<CurveErrors>& floor) {
  Score s;
  std::ostringstream why;
  why << std::setprecision(3);
  s.null_case = truth.at("mechanism").is_null();
  if (s.null_case) {
    s.ranked_first = !d.ranking.finding;
    s.pass = s.ranked_first;
    why << (s.pass ? "null case: no finding, as it should be" : "null case: a false finding (" + d.ranking.reason + ")");
    s.summary = why.str();
    return s;
  }
  const std::string planted = truth.at("mechanism");
  s.ranked_first = d.ranking.finding && d.ranking.candidates.front().mechanism == planted;
  if (d.refit && d.refit->mechanism == planted) {
    const double truth_value = truth.at("parameters").at(truth.at("main_parameter").get<std::string>());
    const double found = d.partners && d.partners->kept ? d.partners->main_after
                         : d.on_every_seed                 ? d.on_every_seed->values.front()
                                                           : d.refit->values.front();
    s.parameter_error = std::abs(found - truth_value) / std::abs(truth_value);
  }
  if (d.errors_after && d.errors_before.total() > 0)
    s.error_reduction = 1.0 - d.errors_after->total() / d.errors_before.total();
  if (d.errors_after && floor) {
    // Curve by curve: a curve the true model fits worse than the unchanged one has nothing to reduce
    // (on the tiny box the shear curves' chaos does that: creep's were 2.34 before and 2.51 for
    // the truth), and in a sum over curves it would cancel what the others have; wherever the refit
    // leaves more than the true model, that counts against it.
    const std::map<std::string, double> before = by_curve(d.errors_before), after = by_curve(*d.errors_after),
                                        truth_left = by_curve(*floor);
    double reducible = 0, left = 0;
    for (const auto& [curve, b] : before) {
      const auto f = truth_left.find(curve);
      const auto a = after.find(curve);
      if (f == truth_left.end() || a == after.end()) continue;
      reducible += std::max(b - f->second, 0.0);
      left += std::max(a->second - f->second, 0.0);
    }
    if (reducible > 0) s.reducible_reduction = 1.0 - left / reducible;
  }
  const std::optional<double>& judged = floor ? s.reducible_reduction : s.error_reduction;
  s.pass = s.ranked_first && s.parameter_error && *s.parameter_error <= 0.25 && judged && *judged >= 0.5;
  const std::string leader = d.ranking.candidates.empty() ? std::string("none") : d.ranking.candidates.front().mechanism;
  why << "planted " << planted << ": ";
  if (s.ranked_first)
    why << "ranked first";
  else if (!d.ranking.finding)
    why << "no finding (" << d.ranking.reason << "; the ranking leads with " << leader << ")";
  else
    why << "not ranked first (" << leader << ")";
  if (s.parameter_error) why << ", main parameter off by " << 100 * *s.parameter_error << " %";
  if (s.error_reduction) why << ", Eq. 1 error reduced by " << 100 * *s.error_reduction << " %";
  if (s.reducible_reduction)
    why << " (" << 100 * *s.reducible_reduction << " % of its part above the true model's, curve by curve)";
  s.summary = why.str();
  return s;
}

}  // namespace ballast::analysis::diagnosis
