#pragma once
// The contact-law interface (YADE's Ip2 + Law2 split, without its macro layers).
//
// A law is one file: a struct with
//   static constexpr const char* name;                       // registry key, e.g. "hertz_mindlin"
//   struct Params { ... };                                    // law-wide options from configuration
//   static Params parse(const nlohmann::json& j, const std::string& where);  // throws ConfigError
//   static PairConstants combine(const Material& a, const Material& b, double r0,
//                                const Params& p);            // once per contact, at creation
//   static ContactOutput evaluate(const PairConstants& c, const ContactInput& in,
//                                 ContactState& s, const Params& p);  // every step, inlined
// and one registration line in its .cpp (the registry lives in solver/, see law_registry.h). The force loop is a template over the law,
// so evaluate() inlines into the hot loop; only the choice of loop is virtual (once per step).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <nlohmann/json.hpp>

#include "ballast/config.h"

namespace ballast::dem {

using Vec3 = Eigen::Vector3d;

// Constants of one material pair at one contact, computed once when the contact is created.
// A law uses the fields it needs; the rest stay zero.
struct PairConstants {
  double e_star = 0;     // Pa, 1/E* = (1-nu_a^2)/E_a + (1-nu_b^2)/E_b
  double g_star = 0;     // Pa, Mindlin: 1/G* = (2-nu_a)/G_a + (2-nu_b)/G_b
  double kso = 0;        // N/m^1.5, YADE HM shear coefficient 8 G* sqrt(R*)
  double kno = 0;        // N/m^1.5, (4/3) E* sqrt(R*)
  double r0 = 0;         // m, equivalent radius at creation
  double mu0 = 0;        // friction coefficient at zero stress dependence
  double c1 = 0, c2 = 0; // stress-dependent friction mu = mu0 + c1/(1 + c2 pm); c2 in 1/Pa
  double sigma_max = 0;  // Pa, CDM; 0 = no yielding
  double beta = 0;       // CDM alphaFac
  double damping_n = 0;  // law-specific viscous coefficients (HM: betan or Tsuji alpha)
  double damping_s = 0;
};

// History carried by a contact across steps and neighbour-list rebuilds.
struct ContactState {
  Vec3 shear_force = Vec3::Zero();  // N, elastic tangential force, global frame
  Vec3 normal = Vec3::Zero();       // the normal of the previous step (zero for a new contact)
  double radius = 0;                // m, CDM current equivalent radius R >= R0 (0 = not yet set)
  double mu = 0;                    // friction coefficient used in the last step
  bool yielding = false;            // took the yield branch in this step (YADE isYielding)
  bool sliding = false;             // hit the Coulomb cap in this step (YADE isSliding)
  Vec3 rolling_moment = Vec3::Zero();  // N m on body 1, modifiers/rolling_resistance.h (zero without it)
};

// Kinematics of one contact in this step, computed by the geometry stage.
struct ContactInput {
  double overlap = 0;                      // m, delta > 0 when overlapping
  Vec3 normal = Vec3::Zero();              // from body 1 to body 2
  Vec3 shear_increment = Vec3::Zero();     // m, tangential relative displacement of 2 wrt 1, this step
  Vec3 tilt_axis = Vec3::Zero();           // n_old x n_new (zero for a new contact)
  Vec3 twist_axis = Vec3::Zero();          // (dt/2) (n . (w1 + w2)) n
  double normal_velocity = 0;              // m/s, n . (v2 - v1) at the contact point (<0 approaching)
  Vec3 tangential_velocity = Vec3::Zero(); // m/s
  double reduced_mass = 0;                 // kg
};

// YADE's ScGeom::rotate: carries a stored shear vector into the new contact frame.
inline Vec3 rotate_into_new_frame(const Vec3& fs, const ContactInput& in) {
  Vec3 r = fs - fs.cross(in.tilt_axis);
  return r - r.cross(in.twist_axis);
}

struct ContactOutput {
  double normal_force = 0;             // N along the normal, >= 0 (repulsive)
  Vec3 shear_force = Vec3::Zero();     // N, tangential force on body 2 (elastic + viscous)
  double kn = 0, ks = 0;               // N/m, stiffnesses for time-step estimates and output
};
// Sign convention (YADE): the force on body 1 is f = -(Fn n + Fs), the force on body 2 is -f.

}  // namespace ballast::dem
