#include "ballast/config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace ballast {
namespace {

struct Unit {
  const char* symbol;
  double factor;
};

// Units accepted per dimension; a unit of another dimension is an error, not a silent conversion.
const std::map<std::string, std::vector<Unit>>& unit_table() {
  static const std::map<std::string, std::vector<Unit>> t = {
      {"pressure", {{"Pa", 1}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}}},
      {"inverse_pressure", {{"1/Pa", 1}, {"1/MPa", 1e-6}}},
      {"length", {{"m", 1}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}}},
      {"mass", {{"kg", 1}, {"g", 1e-3}}},
      {"density", {{"kg/m3", 1}, {"g/cm3", 1e3}}},
      {"force", {{"N", 1}, {"kN", 1e3}}},
      {"velocity", {{"m/s", 1}, {"mm/s", 1e-3}, {"mm/min", 1e-3 / 60}}},
      {"time", {{"s", 1}, {"ms", 1e-3}, {"min", 60}, {"h", 3600}}},
      {"force_rate", {{"N/s", 1}, {"kN/s", 1e3}, {"N/min", 1.0 / 60}, {"kN/min", 1e3 / 60}}},
      {"dimensionless", {{"1", 1}}},
  };
  return t;
}

std::string type_name(const nlohmann::json& j) { return j.type_name(); }

// Walks one JSON object, converting and range-checking its keys; finish() rejects keys nobody read.
class ObjectReader {
 public:
  ObjectReader(const nlohmann::json& j, std::string source, std::string path)
      : j_(j), source_(std::move(source)), path_(std::move(path)) {
    if (!j_.is_object()) fail("", "expected an object, got " + type_name(j_));
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(source_ + ": " + join(key) + ": " + what);
  }
  std::string join(const std::string& key) const {
    if (key.empty()) return path_.empty() ? "/" : path_;
    return path_ + "/" + key;
  }
  const std::string& source() const { return source_; }

  const nlohmann::json& get(const std::string& key) {
    seen_.insert(key);
    auto it = j_.find(key);
    if (it == j_.end()) fail(key, "missing required key");
    return *it;
  }
  bool has(const std::string& key) const { return j_.contains(key); }

  double quantity(const std::string& key, const std::string& dimension) {
    return parse_quantity(get(key), dimension, source_ + ": " + join(key));
  }
  double positive(const std::string& key, const std::string& dimension) {
    double v = quantity(key, dimension);
    if (!(v > 0)) fail(key, "must be > 0, got " + fmt(v));
    return v;
  }
  double non_negative(const std::string& key, const std::string& dimension) {
    double v = quantity(key, dimension);
    if (!(v >= 0)) fail(key, "must be >= 0, got " + fmt(v));
    return v;
  }
  double in_open(const std::string& key, double lo, double hi) {
    double v = quantity(key, "dimensionless");
    if (!(v > lo && v < hi)) fail(key, "must lie in (" + fmt(lo) + ", " + fmt(hi) + "), got " + fmt(v));
    return v;
  }
  long integer(const std::string& key, long min_value) {
    const auto& v = get(key);
    if (!v.is_number_integer()) fail(key, "expected an integer, got " + type_name(v));
    long x = v.get<long>();
    if (x < min_value) fail(key, "must be >= " + std::to_string(min_value) + ", got " + std::to_string(x));
    return x;
  }
  std::string string(const std::string& key) {
    const auto& v = get(key);
    if (!v.is_string()) fail(key, "expected a string, got " + type_name(v));
    return v.get<std::string>();
  }
  std::vector<double> quantities(const std::string& key, const std::string& dimension) {
    const auto& v = get(key);
    if (!v.is_array() || v.empty()) fail(key, "expected a non-empty array");
    std::vector<double> out;
    for (size_t i = 0; i < v.size(); ++i)
      out.push_back(parse_quantity(v[i], dimension, source_ + ": " + join(key) + "/" + std::to_string(i)));
    return out;
  }
  ObjectReader object(const std::string& key) { return ObjectReader(get(key), source_, join(key)); }

  void finish() const {
    for (const auto& [key, value] : j_.items()) {
      if (key.starts_with("_") || seen_.count(key)) continue;
      std::string known;
      for (const auto& k : seen_) known += (known.empty() ? "" : ", ") + k;
      fail(key, "unknown key (expected one of: " + known + ")");
    }
  }

  static std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

 private:
  const nlohmann::json& j_;
  std::string source_;
  std::string path_;
  std::set<std::string> seen_;
};

Sphere parse_sphere(ObjectReader r) {
  Sphere s;
  const auto& c = r.get("centre");
  if (!c.is_array() || c.size() != 3) r.fail("centre", "expected an array of 3 lengths");
  for (int i = 0; i < 3; ++i)
    s.centre[i] = parse_quantity(c[i], "length", r.source() + ": " + r.join("centre") + "/" + std::to_string(i));
  s.radius = r.positive("radius", "length");
  r.finish();
  return s;
}

SpecimenRecipe parse_specimen(ObjectReader r) {
  SpecimenRecipe s;
  ObjectReader b = r.object("box");
  s.box.length = b.positive("length", "length");
  s.box.width = b.positive("width", "length");
  s.box.height = b.positive("height", "length");
  s.box.split_height = b.positive("split_height", "length");
  if (s.box.split_height >= s.box.height) b.fail("split_height", "must be below the box height");
  b.finish();
  s.mass = r.positive("mass", "mass");
  s.target_porosity = r.in_open("target_porosity", 0, 1);
  s.settling_friction = r.non_negative("settling_friction", "dimensionless");
  s.settling_damping = r.quantity("settling_damping", "dimensionless");
  if (!(s.settling_damping >= 0 && s.settling_damping < 1))
    r.fail("settling_damping", "must lie in [0, 1)");
  ObjectReader p = r.object("precompaction");
  s.precompaction_speed = p.positive("speed", "velocity");
  s.precompaction_force = p.positive("force", "force");
  s.precompaction_max_cycles = static_cast<int>(p.integer("max_cycles", 0));
  if (p.has("friction")) s.precompaction_friction = p.positive("friction", "dimensionless");
  p.finish();
  r.finish();
  return s;
}

CompressionProgramme parse_compression(ObjectReader r) {
  CompressionProgramme c;
  c.levels = r.quantities("levels", "force");
  for (size_t i = 0; i < c.levels.size(); ++i) {
    if (!(c.levels[i] > 0)) r.fail("levels", "every level must be > 0");
    if (i > 0 && c.levels[i] <= c.levels[i - 1]) r.fail("levels", "levels must increase");
  }
  c.cycles = static_cast<int>(r.integer("cycles", 1));
  c.hold = r.positive("hold", "time");
  c.long_hold = r.positive("long_hold", "time");
  c.unload_level = r.non_negative("unload_level", "force");
  if (c.unload_level >= c.levels.front()) r.fail("unload_level", "must lie below the first level");
  c.unload_hold = r.positive("unload_hold", "time");
  c.loading_rate = r.positive("loading_rate", "force_rate");
  c.unloading_rate = r.positive("unloading_rate", "force_rate");
  r.finish();
  return c;
}

ShearProgramme parse_shear(ObjectReader r) {
  ShearProgramme s;
  s.normal_loads = r.quantities("normal_loads", "force");
  for (double f : s.normal_loads)
    if (!(f > 0)) r.fail("normal_loads", "every normal load must be > 0");
  s.path = r.positive("path", "length");
  s.speed = r.positive("speed", "velocity");
  s.consolidation_hold = r.non_negative("consolidation_hold", "time");
  r.finish();
  return s;
}

Simulation parse_simulation(ObjectReader r) {
  Simulation s;
  s.time_step_safety = r.in_open("time_step_safety", 0, 1.0000001);
  s.loading_rate_scale = r.positive("loading_rate_scale", "dimensionless");
  s.density_scale = r.positive("density_scale", "dimensionless");
  if (s.density_scale < 1) r.fail("density_scale", "must be >= 1 (it scales densities up)");
  s.recording_interval = r.positive("recording_interval", "time");
  s.shear_ramp = r.non_negative("shear_ramp", "length");
  ObjectReader servo = r.object("servo");
  // The bounds that keep the servo stable on Hertz contacts (force_servo.h).
  s.servo.gain = servo.in_open("gain", 0, 4.0 / 3.0);
  s.servo.integral_gain = servo.quantity("integral_gain", "dimensionless");
  if (!(s.servo.integral_gain >= 0 && s.servo.integral_gain < s.servo.gain))
    servo.fail("integral_gain", "must lie in [0, gain)");
  s.servo.max_speed = servo.positive("max_speed", "velocity");
  s.servo.max_inertial_number = servo.positive("max_inertial_number", "dimensionless");
  servo.finish();
  r.finish();
  return s;
}

RecordingsSource parse_recordings(ObjectReader r) {
  RecordingsSource s;
  s.source = r.string("source");
  if (s.source != "zenodo" && s.source != "surrogate" && s.source != "auto")
    r.fail("source", "expected \"zenodo\", \"surrogate\" or \"auto\", got \"" + s.source + "\"");
  s.zenodo_base_url = r.string("zenodo_base_url");
  s.record = r.integer("record", 1);
  s.timeout = r.positive("timeout", "time");
  s.surrogate_seed = static_cast<std::uint64_t>(r.integer("surrogate_seed", 0));
  r.finish();
  return s;
}

}  // namespace

double parse_quantity(const nlohmann::json& value, const std::string& dimension, const std::string& where) {
  const auto& table = unit_table();
  auto dim = table.find(dimension);
  if (dim == table.end()) throw ConfigError(where + ": internal: unknown dimension " + dimension);
  if (value.is_number()) {
    double v = value.get<double>();
    if (!std::isfinite(v)) throw ConfigError(where + ": value is not finite");
    return v;
  }
  if (!value.is_string())
    throw ConfigError(where + ": expected a number or a string with a unit, got " + value.type_name());
  const std::string text = value.get<std::string>();
  std::istringstream in(text);
  double number = 0;
  std::string unit, rest;
  if (!(in >> number)) throw ConfigError(where + ": cannot read a number from \"" + text + "\"");
  in >> unit >> rest;
  if (!rest.empty()) throw ConfigError(where + ": trailing text in \"" + text + "\"");
  if (unit.empty()) return number;
  std::string accepted;
  for (const Unit& u : dim->second) {
    if (unit == u.symbol) return number * u.factor;
    accepted += (accepted.empty() ? "" : ", ") + std::string(u.symbol);
  }
  throw ConfigError(where + ": unit \"" + unit + "\" is not a " + dimension + " unit (expected one of: " +
                    accepted + ")");
}

Material parse_material(const nlohmann::json& j, const std::string& source, const std::string& path,
                        const std::string& name) {
  ObjectReader r(j, source, path);
  Material m;
  m.name = name;
  m.young = r.positive("young", "pressure");
  m.poisson = r.in_open("poisson", 0, 0.5);
  m.friction = r.non_negative("friction", "dimensionless");
  m.density = r.positive("density", "density");
  if (r.has("sigma_max") != r.has("beta"))
    r.fail(r.has("sigma_max") ? "beta" : "sigma_max", "the CDM needs both sigma_max and beta");
  if (r.has("sigma_max")) {
    m.sigma_max = r.positive("sigma_max", "pressure");
    // YADE refuses sigma_max >= E* for a pair; E* <= E/(1-nu^2) for any partner, so this is necessary.
    if (*m.sigma_max >= m.young) r.fail("sigma_max", "must be below Young's modulus");
    m.beta = r.positive("beta", "dimensionless");
  }
  if (r.has("c1")) m.c1 = r.non_negative("c1", "dimensionless");
  if (r.has("c2")) m.c2 = r.non_negative("c2", "inverse_pressure");
  r.finish();
  return m;
}

const Material& Study::material(const std::string& name) const {
  auto it = materials.find(name);
  if (it == materials.end())
    throw ConfigError(file.string() + ": /materials: no material named '" + name + "'");
  return it->second;
}

Study parse_study(const nlohmann::json& doc, const std::string& source, const std::string& profile) {
  if (!doc.is_object()) throw ConfigError(source + ": /: expected an object");
  nlohmann::json resolved = doc;
  resolved.erase("profiles");
  if (!profile.empty()) {
    if (!doc.contains("profiles") || !doc["profiles"].contains(profile)) {
      std::string names;
      if (doc.contains("profiles") && doc["profiles"].is_object())
        for (const auto& [k, v] : doc["profiles"].items()) names += (names.empty() ? "" : ", ") + k;
      throw ConfigError(source + ": /profiles: no profile '" + profile + "' (have: " + names + ")");
    }
    resolved.merge_patch(doc["profiles"][profile]);
  }

  ObjectReader r(resolved, source, "");
  Study s;
  s.file = source;
  s.profile = profile;
  ObjectReader mats = r.object("materials");
  for (const auto& [name, value] : resolved["materials"].items()) {
    if (name.starts_with("_")) continue;
    s.materials[name] = parse_material(value, source, "/materials/" + name, name);
    mats.get(name);
  }
  mats.finish();
  const auto& ballasts = r.get("ballasts");
  if (!ballasts.is_array() || ballasts.empty()) r.fail("ballasts", "expected a non-empty array of names");
  for (const auto& b : ballasts) {
    if (!b.is_string()) r.fail("ballasts", "expected material names");
    const std::string name = b.get<std::string>();
    if (!s.materials.count(name)) r.fail("ballasts", "'" + name + "' is not a material in /materials");
    s.ballasts.push_back(name);
  }
  ObjectReader models = r.object("models");
  for (const auto& [name, value] : resolved["models"].items()) {
    if (name.starts_with("_")) continue;
    ObjectReader m = models.object(name);
    Model model{name, m.string("material"), m.string("law"), m.string("ballast")};
    if (!s.materials.count(model.material)) m.fail("material", "'" + model.material + "' is not in /materials");
    if (std::find(s.ballasts.begin(), s.ballasts.end(), model.ballast) == s.ballasts.end())
      m.fail("ballast", "'" + model.ballast + "' is not in /ballasts");
    if (model.law.empty()) m.fail("law", "expected a contact-law name");
    // The paper's workflow finds a model's recordings by its name, "<ballast>_<variant>".
    if (!name.starts_with(model.ballast + "_") || name.size() == model.ballast.size() + 1)
      m.fail("ballast", "a model's name must be <ballast>_<variant> (model '" + name + "', ballast '" +
                            model.ballast + "')");
    m.finish();
    s.models[name] = model;
  }
  models.finish();
  s.box_material = r.string("box_material");
  if (!s.materials.count(s.box_material))
    r.fail("box_material", "'" + s.box_material + "' is not a material in /materials");

  ObjectReader clump = r.object("clump");
  const auto& spheres = clump.get("spheres");
  if (!spheres.is_array() || spheres.empty()) clump.fail("spheres", "expected a non-empty array");
  for (size_t i = 0; i < spheres.size(); ++i)
    s.clump.push_back(parse_sphere(ObjectReader(spheres[i], source, "/clump/spheres/" + std::to_string(i))));
  clump.finish();

  s.specimen = parse_specimen(r.object("specimen"));
  s.compression = parse_compression(r.object("compression"));
  s.shear = parse_shear(r.object("shear"));
  s.simulation = parse_simulation(r.object("simulation"));
  if (s.simulation.shear_ramp >= s.shear.path)
    throw ConfigError(source + ": /simulation/shear_ramp: must be shorter than /shear/path");
  s.recordings = parse_recordings(r.object("recordings"));
  {
    ObjectReader c = r.object("comparison");
    s.comparison = {c.positive("force_scale", "dimensionless"), c.positive("vertical_scale", "dimensionless"),
                    c.positive("horizontal_scale", "dimensionless")};
    c.finish();
  }
  {
    ObjectReader w = r.object("workflow");
    const std::string default_profile = w.string("profile");
    const auto& models = w.get("models");
    if (!models.is_array() || models.empty()) w.fail("models", "expected a non-empty array of model names");
    for (const auto& m : models)
      if (!m.is_string() || !s.models.count(m.get<std::string>()))
        w.fail("models", "'" + m.dump() + "' is not a model in /models");
    ObjectReader reps = w.object("repeats");
    for (const auto& [name, n] : resolved["workflow"]["repeats"].items())
      if (!name.starts_with("_")) reps.integer(name, 1);
    // Every profile the file defines needs a repeat count; the one in use becomes Study::repeats.
    std::set<std::string> needed = {"full", default_profile};
    if (doc.contains("profiles") && doc["profiles"].is_object())
      for (const auto& [name, patch] : doc["profiles"].items())
        if (!name.starts_with("_")) needed.insert(name);
    for (const std::string& name : needed) reps.integer(name, 1);
    // Without a profile argument the file's own workflow.profile is in use (check-config writes the
    // profile it resolved there).
    s.repeats = static_cast<int>(reps.integer(profile.empty() ? default_profile : profile, 1));
    reps.finish();
    w.finish();
  }
  r.finish();
  s.resolved = std::move(resolved);
  return s;
}

Study load_study(const std::filesystem::path& file, const std::string& profile) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the offset of the error; turn it into line:column for the message.
    const std::string t = text.str();
    size_t line = 1, col = 1;
    for (size_t i = 0; i + 1 < e.byte && i < t.size(); ++i) {
      if (t[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    throw ConfigError(file.string() + ":" + std::to_string(line) + ":" + std::to_string(col) +
                      ": invalid JSON: " + e.what());
  }
  return parse_study(doc, file.string(), profile);
}

}  // namespace ballast
