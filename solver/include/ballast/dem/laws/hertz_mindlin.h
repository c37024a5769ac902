#pragma once
// The simplified Hertz-Mindlin law of YADE 2023.02a (Ip2_FrictMat_FrictMat_MindlinPhys and
// Law2_ScGeom_MindlinPhys_Mindlin), as specified in shared/research/contact-laws.md section 1:
// Fn = kno delta^1.5 with kno = 4/3 E* sqrt(R*); tangent shear stiffness ks = kso sqrt(delta) with
// kso = 4 sqrt(R*) G_mean/(2 - nu_mean) (YADE's arithmetic means, exact for equal materials);
// incremental shear force rotated into the new contact frame; Coulomb cap mu Fn with
// mu = min(mu_a, mu_b). Optional contact damping, off by default: betan/betas as fractions of the
// critical damping 2 sqrt(m kn), or a restitution coefficient en (Tsuji's nonlinear dashpot).
#include <cmath>
#include <optional>
#include <string>

#include "ballast/dem/contact_law.h"

namespace ballast::dem {

struct HertzMindlin {
  static constexpr const char* name = "hertz_mindlin";

  struct Params {
    double betan = 0;                  // 1, normal damping as a fraction of critical
    double betas = 0;                  // 1, shear damping; equals betan unless given
    std::optional<double> restitution; // en in (0, 1]; excludes betan/betas
  };

  // Keys: "betan", "betas", "en" (all optional); "law" is ignored. Throws ConfigError.
  static Params parse(const nlohmann::json& j, const std::string& where);
  static PairConstants combine(const Material& a, const Material& b, double r0, const Params& p);

  static ContactOutput evaluate(const PairConstants& c, const ContactInput& in, ContactState& s,
                                const Params& p) {
    ContactOutput out;
    const double root = std::sqrt(in.overlap);
    const double elastic = c.kno * in.overlap * root;
    out.kn = 1.5 * c.kno * root;  // tangent stiffness, as YADE stores it
    out.ks = c.kso * root;
    double cn = 0, cs = 0;
    if (p.restitution) {
      cn = c.damping_n * std::sqrt(in.reduced_mass) * std::sqrt(root);
      cs = cn;
    } else if (c.damping_n != 0 || c.damping_s != 0) {
      cn = c.damping_n * 2.0 * std::sqrt(in.reduced_mass * out.kn);
      cs = c.damping_s * 2.0 * std::sqrt(in.reduced_mass * out.ks);
    }
    Vec3 shear = rotate_into_new_frame(s.shear_force, in) - out.ks * in.shear_increment;
    // No attraction: the dashpot may at most cancel the elastic force.
    out.normal_force = std::max(elastic - cn * in.normal_velocity, 0.0);
    s.mu = c.mu0;
    const double cap = out.normal_force * c.mu0;
    const double shear2 = shear.squaredNorm();
    s.sliding = shear2 > cap * cap;
    if (s.sliding) {
      shear *= cap / std::sqrt(shear2);
      out.shear_force = shear;  // a sliding contact is not damped in shear
    } else {
      out.shear_force = shear - cs * in.tangential_velocity;
    }
    s.shear_force = shear;
    return out;
  }
};

}  // namespace ballast::dem
