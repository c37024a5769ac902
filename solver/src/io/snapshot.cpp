// Snapshots: the whole engine state in one HDF5 file, so that a run restarted from it continues bit
// for bit. Arrays are datasets (N x 3 for vectors, N x 4 for quaternions as x y z w); everything
// scalar, the materials, the law and the callers' data are one JSON attribute "meta" (nlohmann
// writes doubles with enough digits to read back the same bits).
#include <stdexcept>

#include "ballast/atomic_file.h"
#include "ballast/dem/simulation.h"
#include "ballast/version.h"
#include "h5.h"

namespace ballast::dem {
namespace {

constexpr const char* kSchema = "ballast-dem-snapshot";
constexpr int kVersion = 2;  // 2: contacts carry a rolling moment

nlohmann::json to_json(const Material& m) {
  nlohmann::json j{{"name", m.name},       {"young", m.young}, {"poisson", m.poisson}, {"friction", m.friction},
                   {"density", m.density}, {"c1", m.c1},       {"c2", m.c2}};
  if (m.sigma_max) j["sigma_max"] = *m.sigma_max;
  if (m.beta) j["beta"] = *m.beta;
  return j;
}

Material material_from(const nlohmann::json& j) {
  Material m;
  m.name = j.at("name").get<std::string>();
  m.young = j.at("young").get<double>();
  m.poisson = j.at("poisson").get<double>();
  m.friction = j.at("friction").get<double>();
  m.density = j.at("density").get<double>();
  m.c1 = j.at("c1").get<double>();
  m.c2 = j.at("c2").get<double>();
  if (j.contains("sigma_max")) m.sigma_max = j.at("sigma_max").get<double>();
  if (j.contains("beta")) m.beta = j.at("beta").get<double>();
  return m;
}

const double* flat(const std::vector<Vec3>& v) { return v.empty() ? nullptr : v.front().data(); }

std::vector<Vec3> vec3s(const h5::File& f, const std::string& name, std::size_t n) {
  const std::vector<double> d = f.doubles(name, n, 3);
  std::vector<Vec3> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = Vec3(d[3 * k], d[3 * k + 1], d[3 * k + 2]);
  return out;
}

// A group's seat and turn, in the meta block: JSON numbers keep every bit of a double.
nlohmann::json to_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json to_json(const GroupTurn& q) { return {q.w(), q.x(), q.y(), q.z()}; }
Vec3 vec3_from_json(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }
GroupTurn quaternion_from_json(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>(), j.at(3).get<double>()};
}

nlohmann::json tilt_to_json(const WallGroup& g) {
  const TiltSeat& t = *g.seat;
  return {{"pivot", to_json(t.pivot)},          {"axis", to_json(t.axis)},
          {"compliance", t.compliance},         {"gain", t.gain},
          {"max_rate", t.max_rate},             {"reach", t.reach},
          {"orientation", to_json(g.orientation)}, {"angular_velocity", to_json(g.angular_velocity)},
          {"moment", to_json(g.moment)},        {"rotational_stiffness", g.rotational_stiffness}};
}

void tilt_from_json(const nlohmann::json& j, WallGroup& g) {
  g.seat = TiltSeat{vec3_from_json(j.at("pivot")), vec3_from_json(j.at("axis")), j.at("compliance").get<double>(),
                    j.at("gain").get<double>(),     j.at("max_rate").get<double>(), j.at("reach").get<double>()};
  g.orientation = quaternion_from_json(j.at("orientation"));
  g.angular_velocity = vec3_from_json(j.at("angular_velocity"));
  g.moment = vec3_from_json(j.at("moment"));
  g.rotational_stiffness = j.at("rotational_stiffness").get<double>();
}

void write_pairs(h5::File& f, const std::string& at, const PairList& pl) {
  const std::size_t n = pl.size();
  std::vector<Vec3> shear(n), normal(n), rolling(n), force(n), torque(n);
  std::vector<double> radius(n), mu(n);
  std::vector<std::uint8_t> yielding(n), sliding(n);
  for (std::size_t p = 0; p < n; ++p) {
    force[p] = pl.force_at(p);
    torque[p] = pl.torque_second_at(p);
    shear[p] = pl.state[p].shear_force;
    normal[p] = pl.state[p].normal;
    radius[p] = pl.state[p].radius;
    mu[p] = pl.state[p].mu;
    yielding[p] = pl.state[p].yielding;
    sliding[p] = pl.state[p].sliding;
    rolling[p] = pl.state[p].rolling_moment;
  }
  f.write(at + "/first", pl.first.data(), n);
  f.write(at + "/second", pl.second.data(), n);
  f.write(at + "/type", pl.type.data(), n);
  f.write(at + "/shear_force", flat(shear), n, 3);
  f.write(at + "/normal", flat(normal), n, 3);
  f.write(at + "/radius", radius.data(), n, 1);
  f.write(at + "/mu", mu.data(), n, 1);
  f.write(at + "/yielding", yielding.data(), n);
  f.write(at + "/sliding", sliding.data(), n);
  f.write(at + "/rolling_moment", flat(rolling), n, 3);
  f.write(at + "/force", flat(force), n, 3);
  f.write(at + "/torque_second", flat(torque), n, 3);
  f.write(at + "/normal_force", pl.normal_force.data(), n, 1);
  f.write(at + "/normal_stiffness", pl.normal_stiffness.data(), n, 1);
}

PairList read_pairs(const h5::File& f, const std::string& at, std::size_t n) {
  PairList pl;
  pl.resize(n);
  pl.first = f.u32(at + "/first", n);
  pl.second = f.u32(at + "/second", n);
  pl.type = f.u32(at + "/type", n);
  const auto shear = vec3s(f, at + "/shear_force", n), normal = vec3s(f, at + "/normal", n);
  const auto radius = f.doubles(at + "/radius", n, 1), mu = f.doubles(at + "/mu", n, 1);
  const auto yielding = f.u8(at + "/yielding", n), sliding = f.u8(at + "/sliding", n);
  const auto rolling = vec3s(f, at + "/rolling_moment", n);
  for (std::size_t p = 0; p < n; ++p)
    pl.state[p] = ContactState{shear[p], normal[p], radius[p], mu[p], yielding[p] != 0, sliding[p] != 0, rolling[p]};
  pl.force = vec3s(f, at + "/force", n);
  pl.torque_second = vec3s(f, at + "/torque_second", n);
  pl.normal_force = f.doubles(at + "/normal_force", n, 1);
  pl.normal_stiffness = f.doubles(at + "/normal_stiffness", n, 1);
  return pl;
}

void check_index(const std::vector<std::uint32_t>& v, std::size_t limit, const std::string& what,
                 const std::filesystem::path& path) {
  for (std::uint32_t x : v)
    if (x >= limit) throw std::runtime_error(path.string() + ": " + what + " refers to " + std::to_string(x) +
                                             " of " + std::to_string(limit));
}

}  // namespace

struct SnapshotAccess {
  static void save(const Simulation& s, const std::filesystem::path& path, const nlohmann::json& user) {
    nlohmann::json meta{{"schema", kSchema},
                        {"version", kVersion},
                        {"code_version", code_version()},
                        {"law", s.law_name_},
                        {"law_options", s.law_options_},
                        {"time", s.time_},
                        {"steps", s.steps_},
                        {"dt", s.dt_},
                        {"gravity", to_json(s.gravity_)},
                        {"damping", s.damping_},
                        {"damp_gravity", s.damp_gravity_},
                        {"skin", s.skin_},
                        {"lists_dirty", s.lists_dirty_},
                        {"builds", s.lists_.builds},
                        {"user", user}};
    for (const Material& m : s.materials_) meta["materials"].push_back(to_json(m));
    for (const PairKey& k : s.table_.keys()) meta["pair_keys"].push_back({k.material1, k.material2, k.r0});
    meta["counts"] = {{"spheres", s.spheres_.size()}, {"clumps", s.clumps_.size()}, {"walls", s.walls_.size()},
                      {"groups", s.groups_.size()},  {"sphere_pairs", s.lists_.spheres.size()},
                      {"wall_pairs", s.lists_.walls.size()},
                      {"reference", s.lists_.reference.sphere_position.size()}};
    for (const WallGroup& g : s.groups_) {
      nlohmann::json gm = {{"name", g.name},
                           {"contacts", g.contacts},
                           {"stiffness", g.stiffness},
                           {"driver", g.driver ? g.driver->save() : g.saved_driver_state}};
      if (g.seat) gm["tilt"] = tilt_to_json(g);
      meta["groups"].push_back(gm);
    }
    for (const GroupTurn& q : s.lists_.reference.group_orientation)
      meta["reference_orientation"].push_back(to_json(q));
    write_atomically(path, [&](const std::filesystem::path& tmp) {
      h5::File f = h5::File::create(tmp);
      f.write_text("meta", meta.dump());
      const Spheres& sp = s.spheres_;
      const std::size_t n = sp.size();
      f.write("spheres/position", flat(sp.position), n, 3);
      f.write("spheres/velocity", flat(sp.velocity), n, 3);
      f.write("spheres/angular_velocity", flat(sp.angular_velocity), n, 3);
      f.write("spheres/radius", sp.radius.data(), n, 1);
      f.write("spheres/clump", sp.clump.data(), n);
      f.write("spheres/material", sp.material.data(), n);
      f.write("spheres/body_offset", flat(sp.body_offset), n, 3);
      const Clumps& c = s.clumps_;
      const std::size_t m = c.size();
      std::vector<double> quats(4 * m);
      for (std::size_t k = 0; k < m; ++k)
        for (int a = 0; a < 4; ++a) quats[4 * k + a] = c.orientation[k].coeffs()[a];
      f.write("clumps/position", flat(c.position), m, 3);
      f.write("clumps/velocity", flat(c.velocity), m, 3);
      f.write("clumps/orientation", quats.data(), m, 4);
      f.write("clumps/angular_momentum", flat(c.angular_momentum), m, 3);
      f.write("clumps/angular_velocity", flat(c.angular_velocity), m, 3);
      f.write("clumps/principal_inertia", flat(c.principal_inertia), m, 3);
      f.write("clumps/mass", c.mass.data(), m, 1);
      f.write("clumps/first_sphere", c.first_sphere.data(), m);
      f.write("clumps/sphere_count", c.sphere_count.data(), m);
      f.write("clumps/dynamic", c.dynamic.data(), m);
      f.write("clumps/force", flat(c.force), m, 3);
      f.write("clumps/torque", flat(c.torque), m, 3);
      const std::size_t w = s.walls_.size();
      std::vector<Vec3> centre(w), normal(w), u(w), v(w);
      std::vector<double> half_u(w), half_v(w);
      std::vector<std::uint32_t> material(w), group(w);
      for (std::size_t k = 0; k < w; ++k) {
        const Wall& x = s.walls_[k];
        centre[k] = x.centre;
        normal[k] = x.normal;
        u[k] = x.u;
        v[k] = x.v;
        half_u[k] = x.half_u;
        half_v[k] = x.half_v;
        material[k] = x.material;
        group[k] = x.group;
      }
      f.write("walls/centre", flat(centre), w, 3);
      f.write("walls/normal", flat(normal), w, 3);
      f.write("walls/u", flat(u), w, 3);
      f.write("walls/v", flat(v), w, 3);
      f.write("walls/half_u", half_u.data(), w, 1);
      f.write("walls/half_v", half_v.data(), w, 1);
      f.write("walls/material", material.data(), w);
      f.write("walls/group", group.data(), w);
      const std::size_t g = s.groups_.size();
      std::vector<Vec3> displacement(g), velocity(g), force(g);
      for (std::size_t k = 0; k < g; ++k) {
        displacement[k] = s.groups_[k].displacement;
        velocity[k] = s.groups_[k].velocity;
        force[k] = s.groups_[k].force;
      }
      f.write("groups/displacement", flat(displacement), g, 3);
      f.write("groups/velocity", flat(velocity), g, 3);
      f.write("groups/force", flat(force), g, 3);
      write_pairs(f, "pairs/spheres", s.lists_.spheres);
      write_pairs(f, "pairs/walls", s.lists_.walls);
      f.write("neighbours/sphere_position", flat(s.lists_.reference.sphere_position),
              s.lists_.reference.sphere_position.size(), 3);
      f.write("neighbours/group_displacement", flat(s.lists_.reference.group_displacement),
              s.lists_.reference.group_displacement.size(), 3);
    });
  }

  static Simulation load(const std::filesystem::path& path, nlohmann::json* user, const std::string& law,
                         const nlohmann::json& law_options) {
    const h5::File f = h5::File::open(path);
    nlohmann::json meta;
    try {
      meta = nlohmann::json::parse(f.text("meta"));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(path.string() + ": attribute 'meta' is not JSON (" + e.what() + ")");
    }
    if (meta.value("schema", "") != kSchema)
      throw std::runtime_error(path.string() + ": not a DEM snapshot (schema '" + meta.value("schema", "") + "')");
    if (meta.value("version", 0) != kVersion)
      throw std::runtime_error(path.string() + ": snapshot version " + std::to_string(meta.value("version", 0)) +
                               ", this program reads version " + std::to_string(kVersion));
    try {
      Simulation s = law.empty() ? Simulation(meta.at("law").get<std::string>(), meta.at("law_options"))
                                 : Simulation(law, law_options);
      for (const auto& m : meta.at("materials")) s.materials_.push_back(material_from(m));
      for (const auto& k : meta.value("pair_keys", nlohmann::json::array())) {
        const auto m1 = k.at(0).get<std::uint32_t>(), m2 = k.at(1).get<std::uint32_t>();
        if (m1 >= s.materials_.size() || m2 >= s.materials_.size())
          throw std::runtime_error(path.string() + ": pair_keys refer to a missing material");
        s.table_.type(m1, m2, k.at(2).get<double>(), s.materials_, s.combiner());
      }
      const auto& counts = meta.at("counts");
      const std::size_t n = counts.at("spheres"), m = counts.at("clumps"), w = counts.at("walls"),
                        g = counts.at("groups");
      Spheres& sp = s.spheres_;
      sp.position = vec3s(f, "spheres/position", n);
      sp.velocity = vec3s(f, "spheres/velocity", n);
      sp.angular_velocity = vec3s(f, "spheres/angular_velocity", n);
      sp.radius = f.doubles("spheres/radius", n, 1);
      sp.clump = f.u32("spheres/clump", n);
      sp.material = f.u32("spheres/material", n);
      sp.body_offset = vec3s(f, "spheres/body_offset", n);
      check_index(sp.clump, m, "spheres/clump", path);
      check_index(sp.material, s.materials_.size(), "spheres/material", path);
      Clumps& c = s.clumps_;
      c.position = vec3s(f, "clumps/position", m);
      c.velocity = vec3s(f, "clumps/velocity", m);
      const std::vector<double> quats = f.doubles("clumps/orientation", m, 4);
      c.orientation.resize(m);
      for (std::size_t k = 0; k < m; ++k)
        c.orientation[k].coeffs() = Eigen::Vector4d(quats[4 * k], quats[4 * k + 1], quats[4 * k + 2], quats[4 * k + 3]);
      c.angular_momentum = vec3s(f, "clumps/angular_momentum", m);
      c.angular_velocity = vec3s(f, "clumps/angular_velocity", m);
      c.principal_inertia = vec3s(f, "clumps/principal_inertia", m);
      c.inverse_inertia.resize(m);
      for (std::size_t k = 0; k < m; ++k) c.inverse_inertia[k] = c.principal_inertia[k].cwiseInverse();
      c.mass = f.doubles("clumps/mass", m, 1);
      c.first_sphere = f.u32("clumps/first_sphere", m);
      c.sphere_count = f.u32("clumps/sphere_count", m);
      c.dynamic = f.u8("clumps/dynamic", m);
      c.force = vec3s(f, "clumps/force", m);
      c.torque = vec3s(f, "clumps/torque", m);
      for (std::size_t k = 0; k < m; ++k)
        if (std::size_t{c.first_sphere[k]} + c.sphere_count[k] > n)
          throw std::runtime_error(path.string() + ": clump " + std::to_string(k) + " has members beyond the spheres");
      sp.inverse_mass.resize(n);
      for (std::size_t k = 0; k < n; ++k) sp.inverse_mass[k] = c.dynamic[sp.clump[k]] ? 1.0 / c.mass[sp.clump[k]] : 0.0;
      const auto centre = vec3s(f, "walls/centre", w), normal = vec3s(f, "walls/normal", w);
      const auto u = vec3s(f, "walls/u", w), v = vec3s(f, "walls/v", w);
      const auto half_u = f.doubles("walls/half_u", w, 1), half_v = f.doubles("walls/half_v", w, 1);
      const auto material = f.u32("walls/material", w), group = f.u32("walls/group", w);
      check_index(material, s.materials_.size(), "walls/material", path);
      check_index(group, g, "walls/group", path);
      for (std::size_t k = 0; k < w; ++k)
        s.walls_.push_back(Wall{centre[k], normal[k], u[k], v[k], half_u[k], half_v[k], material[k], group[k]});
      const auto displacement = vec3s(f, "groups/displacement", g), velocity = vec3s(f, "groups/velocity", g);
      const auto force = vec3s(f, "groups/force", g);
      for (std::size_t k = 0; k < g; ++k) {
        const auto& gm = meta.at("groups").at(k);
        WallGroup wg;
        wg.name = gm.at("name").get<std::string>();
        wg.displacement = displacement[k];
        wg.velocity = velocity[k];
        wg.force = force[k];
        wg.stiffness = gm.at("stiffness").get<double>();
        wg.contacts = gm.at("contacts").get<std::size_t>();
        wg.saved_driver_state = gm.at("driver");
        if (gm.contains("tilt")) tilt_from_json(gm.at("tilt"), wg);
        s.groups_.push_back(std::move(wg));
      }
      s.lists_.spheres = read_pairs(f, "pairs/spheres", counts.at("sphere_pairs"));
      s.lists_.walls = read_pairs(f, "pairs/walls", counts.at("wall_pairs"));
      check_index(s.lists_.spheres.first, n, "pairs/spheres/first", path);
      check_index(s.lists_.spheres.second, n, "pairs/spheres/second", path);
      check_index(s.lists_.walls.first, w, "pairs/walls/first", path);
      check_index(s.lists_.walls.second, n, "pairs/walls/second", path);
      check_index(s.lists_.spheres.type, s.table_.keys().size(), "pairs/spheres/type", path);
      check_index(s.lists_.walls.type, s.table_.keys().size(), "pairs/walls/type", path);
      index_lists(s.lists_, n);
      s.lists_.reference.sphere_position = vec3s(f, "neighbours/sphere_position", counts.at("reference"));
      s.lists_dirty_ = meta.at("lists_dirty").get<bool>();
      // A scene changed since its last list build (a wall group added, or never stepped) holds a
      // reference for the groups it had then; the next step rebuilds the list and replaces it.
      const std::size_t references = f.doubles("neighbours/group_displacement", h5::File::any_rows, 3).size() / 3;
      if (!s.lists_dirty_ && references != g)
        throw std::runtime_error(path.string() + ": neighbours/group_displacement has " + std::to_string(references) +
                                 " rows for " + std::to_string(g) + " wall groups");
      s.lists_.reference.group_displacement = vec3s(f, "neighbours/group_displacement", references);
      for (const auto& q : meta.value("reference_orientation", nlohmann::json::array()))
        s.lists_.reference.group_orientation.push_back(quaternion_from_json(q));
      s.lists_.builds = meta.at("builds").get<std::uint64_t>();
      s.time_ = meta.at("time").get<double>();
      s.steps_ = meta.at("steps").get<std::uint64_t>();
      s.dt_ = meta.at("dt").get<double>();
      s.gravity_ = vec3_from_json(meta.at("gravity"));
      s.damping_ = meta.at("damping").get<double>();
      s.damp_gravity_ = meta.at("damp_gravity").get<bool>();
      s.skin_ = meta.at("skin").get<double>();
      if (user) *user = meta.value("user", nlohmann::json::object());
      return s;
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(path.string() + ": malformed snapshot metadata (" + e.what() + ")");
    }
  }
};

void Simulation::save_snapshot(const std::filesystem::path& path, const nlohmann::json& user) const {
  SnapshotAccess::save(*this, path, user);
}

Simulation Simulation::load_snapshot(const std::filesystem::path& path, nlohmann::json* user, const std::string& law,
                                     const nlohmann::json& law_options) {
  return SnapshotAccess::load(path, user, law, law_options);
}

}  // namespace ballast::dem
