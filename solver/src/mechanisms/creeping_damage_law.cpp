#include "ballast/dem/mechanisms/creeping_damage.h"

#include <cmath>
#include <numbers>

#include "ballast/dem/contact/force_loop.h"
#include "ballast/dem/law_registry.h"
#include "ballast/dem/laws/law_options.h"
#include "ballast/dem/laws/cdm.h"

namespace ballast::dem {
namespace {

class CreepingDamageLoop final : public ForceLoop {
 public:
  explicit CreepingDamageLoop(const CreepParams& p) : cdm_(ConicalDamage::Params{}), params_(p) {}
  const char* law() const override { return "cdm_creep"; }
  PairConstants combine(const Material& a, const Material& b, double r0) const override {
    return cdm_.combine(a, b, r0);
  }
  void sphere_pairs(const ForceContext& ctx, PairList& pl) const override {
    cdm_.sphere_pairs(ctx, pl);
    creep(ctx, pl);
  }
  void wall_pairs(const ForceContext& ctx, PairList& pl) const override {
    cdm_.wall_pairs(ctx, pl);
    creep(ctx, pl);
  }

 private:
  void creep(const ForceContext& ctx, PairList& pl) const {
    const auto n = static_cast<std::ptrdiff_t>(pl.size());
    for_shares(n, n >= min_parallel_pairs, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t p = begin; p < end; ++p) {
        if (!(pl.normal_force[p] > 0)) continue;
        ContactState& s = pl.state[p];
        s.radius = crept_radius(ctx.constants[pl.type[p]], s.radius, pl.normal_force[p], ctx.dt, params_);
      }
    });
  }

  LawForceLoop<ConicalDamage> cdm_;
  CreepParams params_;
};

std::unique_ptr<ForceLoop> make_creeping_damage(const nlohmann::json& j, const std::string& where) {
  return std::make_unique<CreepingDamageLoop>(parse_creep(j, where));
}

[[maybe_unused]] const bool registered = register_law("cdm_creep", &make_creeping_damage);

}  // namespace

CreepParams parse_creep(const nlohmann::json& j, const std::string& where) {
  check_options(j, "cdm_creep", {"creep_time", "creep_exponent"}, where);
  if (!j.contains("creep_time")) throw ConfigError(where + ".creep_time: required by the 'cdm_creep' law");
  CreepParams p;
  p.creep_time = parse_quantity(j.at("creep_time"), "time", where + ".creep_time");
  if (!(p.creep_time > 0)) throw ConfigError(where + ".creep_time: must be > 0");
  if (j.contains("creep_exponent")) {
    const auto& e = j.at("creep_exponent");
    if (!e.is_number() || !(e.get<double>() >= 1))
      throw ConfigError(where + ".creep_exponent: expected a number >= 1");
    p.creep_exponent = e.get<double>();
  }
  return p;
}

namespace {

// r^e, by multiplications where e is a small whole number, as the law's 10 is (pow, cbrt and exp
// here took a third of the reduced blind benchmark's perf samples), by pow otherwise.
double power(double r, double e) {
  if (e != std::floor(e) || e > 64) return std::pow(r, e);
  double result = 1;
  for (auto n = static_cast<unsigned>(e); n > 0; n >>= 1, r *= r)
    if (n & 1) result *= r;
  return result;
}

}  // namespace

double crept_radius(const PairConstants& c, double radius, double normal_force, double dt, const CreepParams& p) {
  if (!(c.sigma_max > 0) || !(normal_force > 0) || !(radius > 0)) return radius;
  // Hertz's peak pressure from Fn = (4/3) E* sqrt(R) delta_e^1.5 and p0 = (2 E*/pi) sqrt(delta_e / R),
  // with delta_e eliminated.
  const double peak = 2.0 * c.e_star / std::numbers::pi * std::cbrt(0.75 * normal_force / (c.e_star * radius * radius));
  const double growth = dt / p.creep_time * power(peak / c.sigma_max, p.creep_exponent);
  // Below a quarter of an ulp of 1, exp rounds to 1: most contacts, far below their strength, skip it.
  return growth < 0x1p-54 ? radius : radius * std::exp(growth);
}

}  // namespace ballast::dem
