#include "ballast/dem/io/scenario.h"

#include <cmath>
#include <fstream>
#include <set>

#include "ballast/dem/law_registry.h"

namespace ballast::dem {
namespace {

// Reads one JSON object under a JSON pointer, for messages; finish() rejects keys nobody read.
class Reader {
 public:
  Reader(const nlohmann::json& j, std::string file, std::string at) : j_(j), file_(std::move(file)), at_(std::move(at)) {
    if (!j_.is_object()) fail("", std::string("expected an object, got ") + j_.type_name());
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(file_ + ": " + where(key) + ": " + what);
  }
  std::string where(const std::string& key) const { return key.empty() ? (at_.empty() ? "/" : at_) : at_ + "/" + key; }
  const std::string& file() const { return file_; }
  bool has(const std::string& key) const { return j_.contains(key); }
  const nlohmann::json& get(const std::string& key) {
    seen_.insert(key);
    if (!j_.contains(key)) fail(key, "missing required key");
    return j_.at(key);
  }
  double quantity(const std::string& key, const std::string& dimension) {
    return parse_quantity(get(key), dimension, file_ + ": " + where(key));
  }
  double positive(const std::string& key, const std::string& dimension) {
    const double v = quantity(key, dimension);
    if (!(v > 0)) fail(key, "must be > 0");
    return v;
  }
  Vec3 vector(const std::string& key, const std::string& dimension) {
    const auto& v = get(key);
    if (!v.is_array() || v.size() != 3) fail(key, "expected an array of 3 quantities");
    Vec3 out;
    for (int a = 0; a < 3; ++a) out[a] = parse_quantity(v[a], dimension, file_ + ": " + where(key) + "/" + std::to_string(a));
    return out;
  }
  Vec3 vector_or(const std::string& key, const std::string& dimension, const Vec3& fallback) {
    return has(key) ? vector(key, dimension) : fallback;
  }
  std::string text(const std::string& key) {
    const auto& v = get(key);
    if (!v.is_string()) fail(key, "expected a string");
    return v.get<std::string>();
  }
  bool flag(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const auto& v = get(key);
    if (!v.is_boolean()) fail(key, "expected true or false");
    return v.get<bool>();
  }
  void finish() const {
    for (const auto& [key, value] : j_.items())
      if (!seen_.count(key) && key.rfind('_', 0) != 0) fail(key, "unknown key");
  }

 private:
  const nlohmann::json& j_;
  std::string file_, at_;
  std::set<std::string> seen_;
};

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_absolute() ? path : base / path;
}

std::uint32_t material_of(Simulation& sim, Reader& r) {
  const std::string name = r.text("material");
  try {
    return sim.material_id(name);
  } catch (const std::out_of_range&) {
    std::string known;
    for (const Material& m : sim.materials()) known += (known.empty() ? "" : ", ") + m.name;
    r.fail("material", "unknown material '" + name + "' (known: " + known + ")");
  }
}

void add_body(Simulation& sim, const nlohmann::json& j, const std::string& file, const std::string& at) {
  Reader r(j, file, at);
  std::vector<Vec3> centres;
  std::vector<double> radii;
  const bool sphere = r.has("sphere");
  if (sphere == r.has("clump")) r.fail("", "give exactly one of 'sphere' and 'clump'");
  const nlohmann::json& members = sphere ? nlohmann::json::array({r.get("sphere")}) : r.get("clump");
  if (!members.is_array() || members.empty()) r.fail("clump", "expected a non-empty array of spheres");
  for (std::size_t k = 0; k < members.size(); ++k) {
    Reader m(members[k], file, r.where(sphere ? "sphere" : "clump/" + std::to_string(k)));
    centres.push_back(m.vector("centre", "length"));
    radii.push_back(m.positive("radius", "length"));
    m.finish();
  }
  const std::uint32_t material = material_of(sim, r);
  BodyMotion motion;
  motion.velocity = r.vector_or("velocity", "velocity", Vec3::Zero());
  motion.angular_velocity = r.vector_or("angular_velocity", "dimensionless", Vec3::Zero());  // rad/s
  motion.dynamic = r.flag("dynamic", true);
  r.finish();
  sim.add_clump(centres, radii, material, motion);
}

void add_wall(Simulation& sim, const nlohmann::json& j, const std::string& file, const std::string& at) {
  Reader r(j, file, at);
  Wall w;
  const std::string group = r.text("group");
  try {
    w.group = sim.wall_group_id(group);
  } catch (const std::out_of_range&) {
    w.group = sim.add_wall_group(group);
  }
  w.centre = r.vector("centre", "length");
  w.normal = r.vector("normal", "dimensionless");
  w.u = r.vector("u", "dimensionless");
  if (!(w.normal.norm() > 0) || !(w.u.norm() > 0)) r.fail("normal", "normal and u must be non-zero");
  w.v = w.normal.normalized().cross(w.u.normalized());
  if (r.has("half_extents")) {
    const auto& h = r.get("half_extents");
    if (!h.is_array() || h.size() != 2) r.fail("half_extents", "expected [half length along u, half length along v]");
    w.half_u = parse_quantity(h[0], "length", file + ": " + r.where("half_extents/0"));
    w.half_v = parse_quantity(h[1], "length", file + ": " + r.where("half_extents/1"));
  }
  w.material = material_of(sim, r);
  r.finish();
  try {
    sim.add_wall(w);
  } catch (const std::invalid_argument& e) {
    r.fail("", e.what());
  }
}

void apply_settings(Simulation& sim, Reader& r) {
  if (r.has("gravity")) sim.set_gravity(r.vector("gravity", "dimensionless"));  // m/s2
  if (r.has("numerical_damping")) {
    const double lambda = r.quantity("numerical_damping", "dimensionless");
    if (!(lambda >= 0 && lambda < 1)) r.fail("numerical_damping", "must lie in [0, 1)");
    sim.set_numerical_damping(lambda, r.flag("damp_gravity", true));
  }
  if (r.has("skin")) sim.set_skin(r.positive("skin", "length"));
  if (r.has("time_step")) {
    const auto& t = r.get("time_step");
    double dt = 0;
    if (t.is_object()) {
      Reader tr(t, r.file(), r.where("time_step"));
      const double fraction = tr.positive("rayleigh_fraction", "dimensionless");
      if (fraction > 1) tr.fail("rayleigh_fraction", "must be <= 1");
      tr.finish();
      dt = fraction * sim.stable_time_step().limit;
    } else {
      dt = r.positive("time_step", "time");
    }
    try {
      sim.set_time_step(dt);
    } catch (const std::invalid_argument& e) {
      r.fail("time_step", e.what());
    }
  }
  if (r.has("wall_groups")) {
    const auto& groups = r.get("wall_groups");
    if (!groups.is_object()) r.fail("wall_groups", "expected an object of groups");
    for (const auto& [name, value] : groups.items()) {
      Reader g(value, r.file(), r.where("wall_groups/" + name));
      std::uint32_t id;
      try {
        id = sim.wall_group_id(name);
      } catch (const std::out_of_range&) {
        g.fail("", "no wall group '" + name + "' (groups are made by the walls that name them)");
      }
      sim.wall_group(id).velocity = g.vector_or("velocity", "velocity", Vec3::Zero());
      g.finish();
    }
  }
}

}  // namespace

Scenario parse_scenario(const nlohmann::json& doc, const std::filesystem::path& file) {
  const std::string name = file.string();
  const std::filesystem::path base = file.parent_path();
  Reader r(doc, name, "");
  std::optional<Simulation> sim;
  if (r.has("start_from")) {
    const auto from = resolve(base, r.text("start_from"));
    try {
      sim.emplace(Simulation::load_snapshot(from));
    } catch (const std::runtime_error& e) {
      r.fail("start_from", e.what());
    }
    if (r.has("law")) r.fail("law", "a run that starts from a snapshot keeps the snapshot's law");
  } else {
    const auto& law = r.get("law");
    if (!law.is_object() || !law.contains("law") || !law.at("law").is_string())
      r.fail("law", "expected an object with the law's name in \"law\" and its options");
    try {
      sim.emplace(law.at("law").get<std::string>(), law);
    } catch (const ConfigError& e) {
      r.fail("law", e.what());
    }
    const auto& materials = r.get("materials");
    if (!materials.is_object() || materials.empty()) r.fail("materials", "expected an object of named materials");
    for (const auto& [mname, value] : materials.items()) {
      if (mname.rfind('_', 0) == 0) continue;
      sim->add_material(parse_material(value, name, "/materials/" + mname, mname));
    }
  }
  if (r.has("bodies")) {
    const auto& bodies = r.get("bodies");
    if (!bodies.is_array()) r.fail("bodies", "expected an array");
    for (std::size_t k = 0; k < bodies.size(); ++k) add_body(*sim, bodies[k], name, "/bodies/" + std::to_string(k));
  }
  if (r.has("walls")) {
    const auto& walls = r.get("walls");
    if (!walls.is_array()) r.fail("walls", "expected an array");
    for (std::size_t k = 0; k < walls.size(); ++k) add_wall(*sim, walls[k], name, "/walls/" + std::to_string(k));
  }
  apply_settings(*sim, r);
  if (!(sim->time_step() > 0)) r.fail("time_step", "missing required key (or a snapshot that has one)");

  Scenario s{std::move(*sim), 0, {}, doc};
  Reader run(r.get("run"), name, "/run");
  if (run.has("duration") == run.has("steps")) run.fail("", "give exactly one of 'duration' and 'steps'");
  if (run.has("duration")) {
    s.end_time = s.simulation.time() + run.positive("duration", "time");
  } else {
    const auto& steps = run.get("steps");
    if (!steps.is_number_unsigned() || steps.get<std::uint64_t>() == 0) run.fail("steps", "expected a positive integer");
    s.end_time = s.simulation.time() + (static_cast<double>(steps.get<std::uint64_t>()) - 0.5) * s.simulation.time_step();
  }
  run.finish();
  if (r.has("output")) {
    Reader out(r.get("output"), name, "/output");
    if (out.has("recording")) s.output.recording = resolve(base, out.text("recording"));
    if (out.has("record_every")) s.output.record_every = out.positive("record_every", "time");
    if (out.has("snapshot")) s.output.snapshot = resolve(base, out.text("snapshot"));
    if (out.has("checkpoint_every")) s.output.checkpoint_every = out.positive("checkpoint_every", "time");
    if (out.has("vtk")) {
      Reader vtk(out.get("vtk"), name, "/output/vtk");
      s.output.vtk_directory = resolve(base, vtk.text("directory"));
      s.output.vtk_every = vtk.positive("every", "time");
      if (vtk.has("prefix")) s.output.vtk_prefix = vtk.text("prefix");
      vtk.finish();
    }
    out.finish();
  }
  r.finish();
  return s;
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot open the scenario file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
  return parse_scenario(doc, file);
}

}  // namespace ballast::dem
