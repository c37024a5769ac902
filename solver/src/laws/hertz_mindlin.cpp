#include "ballast/dem/laws/hertz_mindlin.h"

#include <algorithm>
#include <numbers>

#include "ballast/dem/law_registry.h"
#include "ballast/dem/laws/law_options.h"

namespace ballast::dem {
HertzMindlin::Params HertzMindlin::parse(const nlohmann::json& j, const std::string& where) {
  Params p;
  if (j.is_null()) return p;
  check_options(j, "hertz_mindlin", {"betan", "betas", "en"}, where);
  if (j.contains("en") && (j.contains("betan") || j.contains("betas")))
    throw ConfigError(where + ": give either en or betan/betas, not both (YADE refuses the same)");
  if (j.contains("en")) {
    const double en = option_in(j, "en", where, 0.0, 1.0);
    if (!(en > 0)) throw ConfigError(where + ".en: must be > 0");
    p.restitution = en;
  }
  if (j.contains("betan")) p.betan = option_in(j, "betan", where, 0.0, 1.0);
  p.betas = j.contains("betas") ? option_in(j, "betas", where, 0.0, 1.0) : p.betan;
  return p;
}

PairConstants HertzMindlin::combine(const Material& a, const Material& b, double r0, const Params& p) {
  PairConstants c;
  const double ga = a.young / (2.0 * (1.0 + a.poisson)), gb = b.young / (2.0 * (1.0 + b.poisson));
  c.e_star = a.young * b.young /
             ((1.0 - a.poisson * a.poisson) * b.young + (1.0 - b.poisson * b.poisson) * a.young);
  c.g_star = 1.0 / ((2.0 - a.poisson) / ga + (2.0 - b.poisson) / gb);
  c.r0 = r0;
  c.kno = 4.0 / 3.0 * c.e_star * std::sqrt(r0);
  // YADE 2023.02a combines shear moduli as Mindlin does (8 G* sqrt(R)), not by the arithmetic means of
  // older versions; the two agree for equal materials (tests/solver/laws/README.md, the YADE oracle).
  c.kso = 8.0 * c.g_star * std::sqrt(r0);
  c.mu0 = std::min(a.friction, b.friction);
  if (p.restitution) {
    // Tsuji et al. (1992) as YADE writes it; cn = alpha sqrt(m) delta^(1/4) in evaluate().
    const double log_e = std::log(*p.restitution);
    c.damping_n = -std::sqrt(5.0 / 6.0) * 2.0 * log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi) *
                  std::sqrt(2.0 * c.e_star * std::sqrt(r0));
  } else {
    c.damping_n = p.betan;
    c.damping_s = p.betas;
  }
  return c;
}

BALLAST_REGISTER_LAW(HertzMindlin);

}  // namespace ballast::dem
