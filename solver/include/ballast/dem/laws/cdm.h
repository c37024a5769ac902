#pragma once
// The modified Conical Damage Model of Suhr & Six (2017) with the stress-dependent friction of
// Suhr & Six (2016), as in YADE 2023.02a (FrictMatCDM, Ip2_*_MindlinPhysCDM,
// Law2_ScGeom_MindlinPhysCDM_HertzMindlinCDM); specification in shared/research/contact-laws.md §2-3.
//
// Normal: Hertz on a contact whose equivalent radius R grows (never shrinks) so that the Hertz peak
// pressure never exceeds sigma_max; the growth costs a permanent overlap (R - R0) beta.
// beta is the paper's parameter and YADE's alphaFac = (1 - sin a)/sin a for the cone angle a
// (beta 0.0154 <-> a = 80 deg, 0.0098 <-> 82 deg); configuration gives beta, never a.
// Tangential: incremental Mindlin spring ks = 8 G* sqrt(R delta_e) on the damaged contact, Coulomb cap
// with mu = mu0 + c1/(1 + c2 p_m), p_m the mean pressure on the contact disc. No damping (as in YADE).
#include <cmath>
#include <numbers>

#include "ballast/dem/contact_law.h"

namespace ballast::dem {

// Suhr & Six (2016); c1 = c2 = 0 gives constant friction.
template <class T>
inline T stress_dependent_friction(const T& mu0, const T& c1, const T& c2, const T& mean_pressure) {
  return mu0 + c1 / (1.0 + c2 * mean_pressure);
}

struct ConicalDamage {
  static constexpr const char* name = "cdm";

  struct Params {};  // everything is per material; the block may only hold the law's name

  static Params parse(const nlohmann::json& j, const std::string& where);

  // YADE's Ip2 functors: CDM-CDM pairs take min sigma_max, max beta (min cone angle), min c1, c2;
  // a CDM material against a plain one (the steel box) takes the CDM side's sigma_max and beta and
  // constant friction. Throws ConfigError for a pair YADE refuses.
  static PairConstants combine(const Material& a, const Material& b, double r0, const Params& p);

  template <class T>
  static ContactOutputOf<T> evaluate(const PairConstantsOf<T>& c, const ContactInputOf<T>& in, ContactStateOf<T>& s,
                                     const Params&) {
    ContactOutputOf<T> out;
    T radius = num::select(s.radius == 0, c.r0, s.radius);
    T elastic = in.overlap - (radius - c.r0) * c.beta;
    // Inside the permanent overlap the contact carries nothing but keeps its shear history and
    // flags untouched (YADE returns before updating them). Apart, YADE erases the interaction: a
    // later contact starts undamaged (the force loops end such contacts before they get here).
    const auto apart = in.overlap < 0;
    const auto loaded = elastic >= 0 && !apart;

    const auto yielding =
        c.sigma_max > 0 && 2.0 * c.e_star / std::numbers::pi * num::sqrt(T(elastic / radius)) > c.sigma_max;
    // The radius that puts the Hertz peak pressure exactly on sigma_max at this total overlap:
    // delta_e = h R with h = (pi sigma_max / (2 E*))^2 and delta_e = delta - (R - R0) beta.
    // (Grouped as YADE does, so that steps sitting exactly on sigma_max round the same way.)
    const T root_h = std::numbers::pi * c.sigma_max / 2.0 / c.e_star;
    radius = num::select(yielding, T((in.overlap + c.r0 * c.beta) / (root_h * root_h + c.beta)), radius);
    elastic = num::select(yielding, T(in.overlap - (radius - c.r0) * c.beta), elastic);

    const T contact_radius = num::sqrt(T(radius * elastic));
    out.kn = 4.0 / 3.0 * c.e_star * contact_radius;  // secant, as YADE stores it
    out.normal_force = out.kn * elastic;
    out.ks = 8.0 * c.g_star * contact_radius;

    VecOf<T> shear = rotate_into_new_frame(s.shear_force, in) - out.ks * in.shear_increment;
    // With c1 = 0 the formula gives mu0 exactly (mu0 + 0).
    const T mean_pressure =
        num::select(out.normal_force > 0, T(out.normal_force / (std::numbers::pi * radius * elastic)), T(0));
    const T mu = stress_dependent_friction(c.mu0, c.c1, c.c2, mean_pressure);
    const T cap = out.normal_force * mu;
    const T shear2 = num::squared_norm(shear);
    const auto sliding = shear2 > cap * cap;
    shear = num::select(sliding, VecOf<T>(shear * T(cap / num::sqrt(shear2))), shear);

    s.radius = num::select(loaded, radius, s.radius);
    s.yielding = num::select(loaded, yielding, s.yielding);
    s.mu = num::select(loaded, mu, s.mu);
    s.sliding = num::select(loaded, sliding, s.sliding);
    s.shear_force = num::select(loaded, shear, s.shear_force);
    out.normal_force = num::select(loaded, out.normal_force, T(0));
    out.shear_force = num::select(loaded, shear, zero_vector<T>());
    out.kn = num::select(loaded, out.kn, T(0));
    out.ks = num::select(loaded, out.ks, T(0));
    forget_where(apart, s);
    return out;
  }
};

}  // namespace ballast::dem
