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

double crept_radius(const PairConstants& c, double radius, double normal_force, double dt, const CreepParams& p) {
  if (!(c.sigma_max > 0) || !(normal_force > 0) || !(radius > 0)) return radius;
  // Invert Fn = (4/3) E* sqrt(R) delta_e^1.5 for the elastic overlap, then Hertz's peak pressure.
  const double elastic = std::cbrt(std::pow(0.75 * normal_force / (c.e_star * std::sqrt(radius)), 2.0));
  const double peak = 2.0 * c.e_star / std::numbers::pi * std::sqrt(elastic / radius);
  return radius * std::exp(dt / p.creep_time * std::pow(peak / c.sigma_max, p.creep_exponent));
}

}  // namespace ballast::dem
