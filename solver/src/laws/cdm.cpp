#include "ballast/dem/laws/cdm.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ballast/dem/law_registry.h"

namespace ballast::dem {
namespace {

bool is_cdm(const Material& m) { return m.sigma_max.has_value(); }

double shear_modulus(const Material& m) { return m.young / (2.0 * (1.0 + m.poisson)); }

[[noreturn]] void refuse(const Material& a, const Material& b, const std::string& what) {
  std::ostringstream msg;
  msg << "contact law 'cdm', material pair '" << a.name << "'-'" << b.name << "': " << what;
  throw ConfigError(msg.str());
}

std::string quantity(double v, const char* unit) {
  std::ostringstream s;
  s << v << ' ' << unit;
  return s.str();
}

}  // namespace

ConicalDamage::Params ConicalDamage::parse(const nlohmann::json& j, const std::string& where) {
  if (j.is_null()) return {};
  if (!j.is_object()) throw ConfigError(where + ": expected an object for the 'cdm' law options");
  for (const auto& [key, value] : j.items()) {
    if (key == "law") continue;
    throw ConfigError(where + "." + key +
                      ": the 'cdm' law has no options; sigma_max, beta, c1 and c2 are material "
                      "parameters");
  }
  return {};
}

PairConstants ConicalDamage::combine(const Material& a, const Material& b, double r0,
                                     const Params&) {
  PairConstants c;
  const double ga = shear_modulus(a), gb = shear_modulus(b);
  c.e_star = a.young * b.young /
             ((1.0 - a.poisson * a.poisson) * b.young + (1.0 - b.poisson * b.poisson) * a.young);
  c.g_star = 1.0 / ((2.0 - a.poisson) / ga + (2.0 - b.poisson) / gb);
  c.r0 = r0;
  c.mu0 = std::min(a.friction, b.friction);  // YADE: tan(min(friction angle))

  if (is_cdm(a) && is_cdm(b)) {
    c.sigma_max = std::min(*a.sigma_max, *b.sigma_max);
    c.beta = std::max(*a.beta, *b.beta);  // the smaller cone angle has the larger beta
    c.c1 = std::min(a.c1, b.c1);
    c.c2 = std::min(a.c2, b.c2);
  } else if (is_cdm(a) || is_cdm(b)) {
    const Material& damaged = is_cdm(a) ? a : b;
    c.sigma_max = *damaged.sigma_max;
    c.beta = *damaged.beta;  // friction against a plain material (the box) stays constant
    if (a.poisson <= 0 || b.poisson <= 0)
      refuse(a, b, "both Poisson ratios must be > 0 for a CDM material against a plain one");
  }  // Two plain materials keep sigma_max = 0: Hertz-Mindlin without yield (YADE 2023.02a's
     // MindlinPhys also takes Mindlin's G* for the shear stiffness).
  c.kno = 4.0 / 3.0 * c.e_star * std::sqrt(r0);
  c.kso = 8.0 * c.g_star * std::sqrt(r0);

  if (is_cdm(a) || is_cdm(b)) {
    if (!(c.beta > 0) || !std::isfinite(c.beta))
      refuse(a, b, "beta = " + quantity(c.beta, "") +
                       "is outside (0, inf), i.e. the cone angle asin(1/(1+beta)) is outside "
                       "(0, pi/2)");
    if (!(c.mu0 > 0)) refuse(a, b, "the friction coefficient must be > 0");
    if (!(c.sigma_max > 0)) refuse(a, b, "sigma_max = " + quantity(c.sigma_max, "Pa") + " must be > 0");
    if (c.sigma_max >= c.e_star)
      refuse(a, b, "sigma_max = " + quantity(c.sigma_max, "Pa") + " must be below the pair's E* = " +
                       quantity(c.e_star, "Pa"));
    if (c.c1 < 0) refuse(a, b, "c1 = " + quantity(c.c1, "") + "must be >= 0");
    if (c.c2 < 0) refuse(a, b, "c2 = " + quantity(c.c2, "1/Pa") + " must be >= 0");
  }
  return c;
}

BALLAST_REGISTER_LAW(ConicalDamage);

}  // namespace ballast::dem
