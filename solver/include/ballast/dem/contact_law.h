#pragma once
// The contact-law interface (YADE's Ip2 + Law2 split, without its macro layers).
//
// A law is one file: a struct with
//   static constexpr const char* name;                       // registry key, e.g. "hertz_mindlin"
//   struct Params { ... };                                    // law-wide options from configuration
//   static Params parse(const nlohmann::json& j, const std::string& where);  // throws ConfigError
//   static PairConstants combine(const Material& a, const Material& b, double r0,
//                                const Params& p);            // once per contact, at creation
//   template <class T>
//   static ContactOutputOf<T> evaluate(const PairConstantsOf<T>& c, const ContactInputOf<T>& in,
//                                      ContactStateOf<T>& s, const Params& p);  // every step, inlined
// and one registration line in its .cpp (the registry lives in solver/, see law_registry.h). The force loop is a template over the law,
// so evaluate() inlines into the hot loop; only the choice of loop is virtual (once per step).
// T is double (one contact) or a Pack (one contact per SIMD lane, lanes.h): evaluate() is written
// once, with num:: operations and selections where a branch would be, and the sphere and wall
// passes run it over packs. It is called only on touching pairs (overlap >= 0): the loops end the others.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <nlohmann/json.hpp>

#include "ballast/config.h"
#include "ballast/dem/lanes.h"

namespace ballast::dem {

using Vec3 = Eigen::Vector3d;

// Constants of one material pair at one contact, computed once when the contact is created.
// A law uses the fields it needs; the rest stay zero. T is double, or a Pack of contacts (lanes.h).
template <class T>
struct PairConstantsOf {
  T e_star = 0;     // Pa, 1/E* = (1-nu_a^2)/E_a + (1-nu_b^2)/E_b
  T g_star = 0;     // Pa, Mindlin: 1/G* = (2-nu_a)/G_a + (2-nu_b)/G_b
  T kso = 0;        // N/m^1.5, YADE HM shear coefficient 8 G* sqrt(R*)
  T kno = 0;        // N/m^1.5, (4/3) E* sqrt(R*)
  T r0 = 0;         // m, equivalent radius at creation
  T mu0 = 0;        // friction coefficient at zero stress dependence
  T c1 = 0, c2 = 0; // stress-dependent friction mu = mu0 + c1/(1 + c2 pm); c2 in 1/Pa
  T sigma_max = 0;  // Pa, CDM; 0 = no yielding
  T beta = 0;       // CDM alphaFac
  T damping_n = 0;  // law-specific viscous coefficients (HM: betan or Tsuji alpha)
  T damping_s = 0;
};
using PairConstants = PairConstantsOf<double>;

// History carried by a contact across steps and neighbour-list rebuilds.
template <class T>
struct ContactStateOf {
  VecOf<T> shear_force = zero_vector<T>();  // N, elastic tangential force, global frame
  VecOf<T> normal = zero_vector<T>();       // the normal of the previous step (zero for a new contact)
  T radius = 0;                             // m, CDM current equivalent radius R >= R0 (0 = not yet set)
  T mu = 0;                                 // friction coefficient used in the last step
  MaskOf<T> yielding{false};                // took the yield branch in this step (YADE isYielding)
  MaskOf<T> sliding{false};                 // hit the Coulomb cap in this step (YADE isSliding)
  VecOf<T> rolling_moment = zero_vector<T>();  // N m on body 1, modifiers/rolling_resistance.h (zero without it)
};
using ContactState = ContactStateOf<double>;

// The history of the contacts where `ended` holds is dropped (YADE erases the interaction).
template <class T>
inline void forget_where(const MaskOf<T>& ended, ContactStateOf<T>& s) {
  const ContactStateOf<T> none;
  s.shear_force = num::select(ended, none.shear_force, s.shear_force);
  s.normal = num::select(ended, none.normal, s.normal);
  s.radius = num::select(ended, none.radius, s.radius);
  s.mu = num::select(ended, none.mu, s.mu);
  s.yielding = num::select(ended, none.yielding, s.yielding);
  s.sliding = num::select(ended, none.sliding, s.sliding);
  s.rolling_moment = num::select(ended, none.rolling_moment, s.rolling_moment);
}

// Kinematics of one contact in this step, computed by the geometry stage.
template <class T>
struct ContactInputOf {
  T overlap = 0;                                    // m, delta > 0 when overlapping
  VecOf<T> normal = zero_vector<T>();               // from body 1 to body 2
  VecOf<T> shear_increment = zero_vector<T>();      // m, tangential relative displacement of 2 wrt 1, this step
  VecOf<T> tilt_axis = zero_vector<T>();            // n_old x n_new (zero for a new contact)
  VecOf<T> twist_axis = zero_vector<T>();           // (dt/2) (n . (w1 + w2)) n
  T normal_velocity = 0;                            // m/s, n . (v2 - v1) at the contact point (<0 approaching)
  VecOf<T> tangential_velocity = zero_vector<T>();  // m/s
  T reduced_mass = 0;                               // kg
};
using ContactInput = ContactInputOf<double>;

// YADE's ScGeom::rotate: carries a stored shear vector into the new contact frame.
template <class V, class T>
inline V rotate_into_new_frame(const V& fs, const ContactInputOf<T>& in) {
  const V r = fs - num::cross(fs, in.tilt_axis);
  return r - num::cross(r, in.twist_axis);
}

template <class T>
struct ContactOutputOf {
  T normal_force = 0;                        // N along the normal, >= 0 (repulsive)
  VecOf<T> shear_force = zero_vector<T>();   // N, tangential force on body 2 (elastic + viscous)
  T kn = 0, ks = 0;                          // N/m, stiffnesses for time-step estimates and output
};
using ContactOutput = ContactOutputOf<double>;
// Sign convention (YADE): the force on body 1 is f = -(Fn n + Fs), the force on body 2 is -f.

}  // namespace ballast::dem
