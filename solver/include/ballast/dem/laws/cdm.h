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
inline double stress_dependent_friction(double mu0, double c1, double c2, double mean_pressure) {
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

  static ContactOutput evaluate(const PairConstants& c, const ContactInput& in, ContactState& s,
                                const Params&) {
    ContactOutput out;
    if (in.overlap < 0) {  // YADE erases the interaction: a later contact starts undamaged
      s = ContactState{};
      return out;
    }
    if (s.radius == 0) s.radius = c.r0;
    double elastic = in.overlap - (s.radius - c.r0) * c.beta;
    // Inside the permanent overlap the contact carries nothing but keeps its shear history and
    // flags untouched (YADE returns before updating them).
    if (elastic < 0) return out;

    s.yielding = false;
    if (c.sigma_max > 0 &&
        2.0 * c.e_star / std::numbers::pi * std::sqrt(elastic / s.radius) > c.sigma_max) {
      s.yielding = true;
      // The radius that puts the Hertz peak pressure exactly on sigma_max at this total overlap:
      // delta_e = h R with h = (pi sigma_max / (2 E*))^2 and delta_e = delta - (R - R0) beta.
      // (Grouped as YADE does, so that steps sitting exactly on sigma_max round the same way.)
      const double root_h = std::numbers::pi * c.sigma_max / 2.0 / c.e_star;
      s.radius = (in.overlap + c.r0 * c.beta) / (root_h * root_h + c.beta);
      elastic = in.overlap - (s.radius - c.r0) * c.beta;
    }

    const double contact_radius = std::sqrt(s.radius * elastic);
    out.kn = 4.0 / 3.0 * c.e_star * contact_radius;  // secant, as YADE stores it
    out.normal_force = out.kn * elastic;
    out.ks = 8.0 * c.g_star * contact_radius;

    Vec3 shear = rotate_into_new_frame(s.shear_force, in) - out.ks * in.shear_increment;
    if (c.c1 == 0) {
      s.mu = c.mu0;  // what the formula gives, without its two divisions
    } else {
      const double mean_pressure =
          out.normal_force > 0 ? out.normal_force / (std::numbers::pi * s.radius * elastic) : 0.0;
      s.mu = stress_dependent_friction(c.mu0, c.c1, c.c2, mean_pressure);
    }
    const double cap = out.normal_force * s.mu;
    s.sliding = shear.squaredNorm() > cap * cap;
    if (s.sliding) shear *= cap / shear.norm();
    s.shear_force = shear;
    out.shear_force = shear;
    return out;
  }
};

}  // namespace ballast::dem
