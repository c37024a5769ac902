#pragma once
// Reads the YADE single-contact histories of tests/solver/laws/data (made by
// scripts/oracles/yade/single_contact.py) and replays their kinematics through a law's evaluate():
// leap-frog positions (x += v dt, YADE's NewtonIntegrator), YADE's ScGeom for sphere-sphere and
// sphere-wall (ratcheting-free relative velocity, approximate frame rotation), contact created at
// overlap >= 0 and erased when the overlap becomes negative.
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/config.h"
#include "ballast/dem/contact_law.h"

namespace ballast::dem::oracle {

struct Body {
  bool sphere = true;  // else an axis-aligned wall
  double radius = 0;
  Vec3 pos0 = Vec3::Zero();
  double mass = 0;
  bool dynamic = false;
  std::string material;
  int axis = 2, sense = 0;  // walls only
};

// One step as YADE recorded it, after its law ran. Bodies are in interaction order (id1, id2).
struct Row {
  int step = 0;
  bool real = false;
  std::array<Vec3, 2> x, v, w;
  double overlap = 0;
  Vec3 normal, shear_increment, normal_force, shear_force, shear_elastic, normal_viscous;
  double kn = 0, ks = 0, radius = 0, mu = 0;
  bool yielding = false, sliding = false;
};

struct Case {
  std::string name, law, partner;
  bool hertzian = true;
  double dt = 0;
  double betan = 0;
  bool prescribed = true;  // else body motion follows the contact force (free leap-frog)
  std::array<Body, 2> bodies;
  nlohmann::json yade_phys;  // YADE's pair constants at creation
  std::vector<Row> rows;
};

struct Suite {
  std::string yade_version;
  std::map<std::string, Material> materials;
  std::vector<Case> cases;
  const Case& get(const std::string& name) const;
};

Suite load_suite(const std::filesystem::path& dir);
const Suite& data_suite();  // tests/solver/laws/data, loaded once

// YADE's geometry of one step. previous_normal is zero for a new contact.
struct Geometry {
  ContactInput input;
  double radius1 = 0, radius2 = 0;  // ScGeom refR1/refR2 (a Hertzian wall's is 1e8 r)
  double equivalent_radius() const { return radius1 * radius2 / (radius1 + radius2); }
};
Geometry yade_geometry(const Case& c, const std::array<Vec3, 2>& x, const std::array<Vec3, 2>& v,
                       const std::array<Vec3, 2>& w, const Vec3& previous_normal);

// One replayed step: what the replay computed, to compare with the row of the same index.
struct Replayed {
  bool real = false;
  Geometry geometry;
  ContactOutput out;
  ContactState state;
  std::array<Vec3, 2> x, v, w;
};

// Replays a case through Law (combine once per contact, evaluate every step).
template <class Law>
std::vector<Replayed> replay(const Suite& suite, const Case& c, const typename Law::Params& params) {
  std::vector<Replayed> result;
  const Material& m1 = suite.materials.at(c.bodies[0].material);
  const Material& m2 = suite.materials.at(c.bodies[1].material);
  std::array<Vec3, 2> x{c.bodies[0].pos0, c.bodies[1].pos0};
  std::array<Vec3, 2> v = c.rows.front().v, w = c.rows.front().w;
  bool alive = false;
  ContactState state;
  PairConstants pair;
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    if (k > 0) {
      if (c.prescribed) {
        v = c.rows[k].v;
        w = c.rows[k].w;
      } else {
        const Replayed& prev = result.back();
        const Vec3 f2 = prev.out.normal_force * prev.geometry.input.normal + prev.out.shear_force;
        if (c.bodies[0].dynamic) v[0] -= c.dt * (f2 / c.bodies[0].mass);
        if (c.bodies[1].dynamic) v[1] += c.dt * (f2 / c.bodies[1].mass);
      }
      x[0] += c.dt * v[0];
      x[1] += c.dt * v[1];
    }
    Replayed r;
    r.x = x;
    r.v = v;
    r.w = w;
    r.geometry = yade_geometry(c, x, v, w, alive ? state.normal : Vec3::Zero());
    if (!alive && r.geometry.input.overlap >= 0) {
      alive = true;
      state = ContactState{};
      pair = Law::combine(m1, m2, r.geometry.equivalent_radius(), params);
    } else if (alive && r.geometry.input.overlap < 0) {
      alive = false;
    }
    if (alive) {
      r.out = Law::evaluate(pair, r.geometry.input, state, params);
      state.normal = r.geometry.input.normal;
    }
    r.real = alive;
    r.state = state;
    result.push_back(r);
  }
  return result;
}

}  // namespace ballast::dem::oracle
