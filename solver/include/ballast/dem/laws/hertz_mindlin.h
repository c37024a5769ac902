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

  template <class T>
  static ContactOutputOf<T> evaluate(const PairConstantsOf<T>& c, const ContactInputOf<T>& in, ContactStateOf<T>& s,
                                     const Params& p) {
    ContactOutputOf<T> out;
    const T root = num::sqrt(in.overlap);
    const T elastic = c.kno * in.overlap * root;
    out.kn = 1.5 * c.kno * root;  // tangent stiffness, as YADE stores it
    out.ks = c.kso * root;
    T cn = 0, cs = 0;
    if (p.restitution) {
      cn = c.damping_n * num::sqrt(in.reduced_mass) * num::sqrt(root);
      cs = cn;
    } else {
      const auto damped = c.damping_n != 0 || c.damping_s != 0;
      cn = num::select(damped, c.damping_n * 2.0 * num::sqrt(in.reduced_mass * out.kn), T(0));
      cs = num::select(damped, c.damping_s * 2.0 * num::sqrt(in.reduced_mass * out.ks), T(0));
    }
    VecOf<T> shear = rotate_into_new_frame(s.shear_force, in) - out.ks * in.shear_increment;
    // No attraction: the dashpot may at most cancel the elastic force.
    out.normal_force = num::at_least_zero(T(elastic - cn * in.normal_velocity));
    s.mu = c.mu0;
    const T cap = out.normal_force * c.mu0;
    const T shear2 = num::squared_norm(shear);
    s.sliding = shear2 > cap * cap;
    shear = num::select(s.sliding, VecOf<T>(shear * T(cap / num::sqrt(shear2))), shear);
    // A sliding contact is not damped in shear.
    out.shear_force = num::select(s.sliding, shear, VecOf<T>(shear - cs * in.tangential_velocity));
    s.shear_force = shear;
    return out;
  }
};

}  // namespace ballast::dem
