#include "yade_oracle.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace ballast::dem::oracle {
namespace {

Vec3 vec(const nlohmann::json& j) { return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()); }

Material material(const std::string& name, const nlohmann::json& j) {
  Material m;
  m.name = name;
  m.young = j.at("young");
  m.poisson = j.at("poisson");
  m.density = j.at("density");
  m.friction = j.at("mu");
  if (j.at("cdm").get<bool>()) {
    m.sigma_max = j.at("sigma_max").get<double>();
    // YADE takes the cone angle (the script passes asin(1/(1+beta)), or 85 deg for the check) and
    // forms alphaFac = (1 - sin a)/sin a: the same round trip here gives YADE's beta to the last
    // bit (0.0154 comes back as 0.015400000000000075), which decides steps that sit exactly on
    // sigma_max.
    const double alpha = j.contains("beta") ? std::asin(1.0 / (1.0 + j.at("beta").get<double>()))
                                            : j.at("alpha_deg").get<double>() * (std::numbers::pi / 180.0);  // math.radians
    m.beta = (1.0 - std::sin(alpha)) / std::sin(alpha);
    m.c1 = j.at("c1");
    m.c2 = j.at("c2");
  }
  return m;
}

std::vector<Row> read_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> col;
  {
    std::istringstream header(line);
    std::string name;
    for (std::size_t i = 0; std::getline(header, name, ','); ++i) col[name] = i;
  }
  std::vector<Row> rows;
  std::vector<double> f;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    f.clear();
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) f.push_back(std::stod(field));
    if (f.size() != col.size())
      throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": expected " +
                               std::to_string(col.size()) + " fields");
    auto at = [&](const std::string& name) { return f.at(col.at(name)); };
    auto v3 = [&](const std::string& prefix) { return Vec3(at(prefix + "x"), at(prefix + "y"), at(prefix + "z")); };
    Row r;
    r.step = static_cast<int>(at("step"));
    r.real = at("real") != 0;
    for (int b = 0; b < 2; ++b) {
      const std::string i = std::to_string(b + 1);
      r.x[b] = v3("x" + i);
      r.v[b] = v3("v" + i);
      r.w[b] = v3("w" + i);
    }
    r.overlap = at("overlap");
    r.normal = v3("n");
    r.shear_increment = v3("dus");
    r.normal_force = v3("fn");
    r.shear_force = v3("fs");
    r.shear_elastic = v3("se");
    r.normal_viscous = v3("nv");
    r.kn = at("kn");
    r.ks = at("ks");
    r.radius = at("R");
    r.mu = at("mu");
    r.yielding = at("yielding") != 0;
    r.sliding = at("sliding") != 0;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

const Case& Suite::get(const std::string& name) const {
  for (const Case& c : cases)
    if (c.name == name) return c;
  throw std::out_of_range("no oracle case " + name);
}

Suite load_suite(const std::filesystem::path& dir) {
  std::ifstream in(dir / "cases.json");
  if (!in) throw std::runtime_error("cannot open " + (dir / "cases.json").string());
  const nlohmann::json meta = nlohmann::json::parse(in);
  Suite s;
  s.yade_version = meta.at("yade_version");
  for (const auto& [name, m] : meta.at("materials").items()) s.materials[name] = material(name, m);
  for (const nlohmann::json& j : meta.at("cases")) {
    Case c;
    c.name = j.at("name");
    c.law = j.at("law");
    c.partner = j.at("partner");
    c.hertzian = j.at("hertzian");
    c.dt = j.at("dt");
    c.betan = j.at("betan");
    c.prescribed = j.at("prescribed");
    c.yade_phys = j.at("yade_phys");
    for (int b = 0; b < 2; ++b) {
      const nlohmann::json& jb = j.at("bodies").at(b);
      Body& body = c.bodies[b];
      body.sphere = jb.at("shape") == "sphere";
      body.pos0 = vec(jb.at("pos0"));
      body.mass = jb.at("mass");
      body.dynamic = jb.at("dynamic");
      body.material = jb.at("material");
      if (body.sphere) {
        body.radius = jb.at("radius");
      } else {
        body.axis = jb.at("axis");
        body.sense = jb.at("sense");
      }
    }
    c.rows = read_rows(dir / (c.name + ".csv"));
    s.cases.push_back(std::move(c));
  }
  return s;
}

const Suite& data_suite() {
  static const Suite suite = load_suite(std::filesystem::path(BALLAST_SOURCE_DIR) / "tests/solver/laws/data");
  return suite;
}

Geometry yade_geometry(const Case& c, const std::array<Vec3, 2>& x, const std::array<Vec3, 2>& v,
                       const std::array<Vec3, 2>& w, const Vec3& previous_normal) {
  Geometry g;
  ContactInput& in = g.input;
  const Body& b2 = c.bodies[1];
  if (c.bodies[0].sphere) {
    Vec3 d = x[1] - x[0];
    const double dist = d.norm();
    in.normal = d / dist;
    g.radius1 = c.bodies[0].radius;
    g.radius2 = b2.radius;
    in.overlap = g.radius1 + g.radius2 - dist;
  } else {
    const int ax = c.bodies[0].axis;
    const double dist = x[1][ax] - x[0][ax];
    in.normal = Vec3::Zero();
    in.normal[ax] = c.bodies[0].sense == 0 ? (dist > 0 ? 1.0 : -1.0) : (c.bodies[0].sense == 1 ? 1.0 : -1.0);
    g.radius1 = c.hertzian ? 1e8 * b2.radius : b2.radius;
    g.radius2 = b2.radius;
    in.overlap = -(std::abs(dist) - b2.radius);
  }
  if (previous_normal != Vec3::Zero()) {
    in.tilt_axis = previous_normal.cross(in.normal);
    in.twist_axis = (c.dt * 0.5 * previous_normal.dot(w[0] + w[1])) * previous_normal;
  }
  // Both functors use McNamara's ratcheting-free relative velocity by default.
  const double alpha = (g.radius1 + g.radius2) / (g.radius1 + g.radius2 - in.overlap);
  const Vec3 rel = (v[1] - v[0]) * alpha + w[1].cross(-g.radius2 * in.normal) - w[0].cross(g.radius1 * in.normal);
  in.tangential_velocity = rel - in.normal.dot(rel) * in.normal;
  // YADE 2023.02a's HM dashpot takes the plain normal velocity, without McNamara's factor
  // (data/hm_sphere_slide_damped: normalViscous / cn equals n.(v2 - v1) to the last digit).
  in.normal_velocity = in.normal.dot(v[1] - v[0]);
  in.shear_increment = in.tangential_velocity * c.dt;
  const double m1 = c.bodies[0].mass, m2 = b2.mass;
  if (!c.bodies[0].dynamic && b2.dynamic) in.reduced_mass = m2;
  else if (!b2.dynamic && c.bodies[0].dynamic) in.reduced_mass = m1;
  else in.reduced_mass = m1 * m2 / (m1 + m2);
  return g;
}

}  // namespace ballast::dem::oracle
