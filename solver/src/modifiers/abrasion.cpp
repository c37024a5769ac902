#include "ballast/dem/modifiers/abrasion.h"

#include <cmath>

#include "ballast/dem/law_registry.h"
#include "ballast/dem/laws/law_options.h"
#include "ballast/dem/modifiers/modifier_loop.h"

namespace ballast::dem {
namespace {

// The slip speed: the tangential part of the contact point's relative velocity.
double slip_speed(const Vec3& v_rel, const Vec3& n) { return (v_rel - n.dot(v_rel) * n).norm(); }

class AbrasionLoop final : public ModifierLoop {
 public:
  AbrasionLoop(std::unique_ptr<ForceLoop> base, const AbrasionParams& p) : ModifierLoop(std::move(base)), params_(p) {}

 private:
  void after_sphere_pairs(const ForceContext& ctx, PairList& pl) const override {
    const Spheres& s = ctx.spheres;
    const auto n = static_cast<std::ptrdiff_t>(pl.size());
    for_shares(n, n >= parallel_thresholds().pairs, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t p = begin; p < end; ++p) {
        ContactState& st = pl.state[p];
        if (!pl.touching[p] || !st.sliding) continue;
        const std::uint32_t i = pl.first[p], j = pl.second[p];
        const double overlap = s.radius[i] + s.radius[j] - (s.position[j] - s.position[i]).norm();
        const Vec3 v = detail::incident_velocity(s.velocity[i], s.angular_velocity[i], s.radius[i], s.velocity[j],
                                                 s.angular_velocity[j], s.radius[j], overlap, st.normal);
        st.radius = worn_radius(ctx.constants[pl.type[p]], st, pl.normal_force[p], slip_speed(v, st.normal) * ctx.dt, params_);
      }
    });
  }

  void after_wall_pairs(const ForceContext& ctx, PairList& pl) const override {
    const Spheres& s = ctx.spheres;
    const auto n = static_cast<std::ptrdiff_t>(pl.size());
    for_shares(n, n >= parallel_thresholds().pairs, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t p = begin; p < end; ++p) {
        ContactState& st = pl.state[p];
        if (!in_contact(st) || !st.sliding) continue;
        const PlacedWall& w = ctx.walls[pl.first[p]];
        const std::uint32_t k = pl.second[p];
        const double r = s.radius[k];
        const WallGap gap = wall_gap(w, s.position[k], r);
        const Vec3 v = detail::incident_velocity(wall_velocity_at(w, s.position[k] - gap.distance * gap.normal),
                                                 Vec3::Zero(), hertzian_wall_factor * r, s.velocity[k],
                                                 s.angular_velocity[k], r, gap.overlap, st.normal);
        st.radius = worn_radius(ctx.constants[pl.type[p]], st, pl.normal_force[p], slip_speed(v, st.normal) * ctx.dt, params_);
      }
    });
  }

  AbrasionParams params_;
};

std::unique_ptr<ForceLoop> wrap(std::unique_ptr<ForceLoop> base, const nlohmann::json& options, const std::string& where) {
  return std::make_unique<AbrasionLoop>(std::move(base), parse_abrasion(options, where));
}

[[maybe_unused]] const bool registered = register_law_modifier("abrasion", &wrap);

}  // namespace

AbrasionParams parse_abrasion(const nlohmann::json& j, const std::string& where) {
  check_options(j, "abrasion", {"wear_length"}, where);
  if (!j.contains("wear_length")) throw ConfigError(where + ".wear_length: required by 'abrasion'");
  AbrasionParams p{parse_quantity(j.at("wear_length"), "length", where + ".wear_length")};
  if (!(p.wear_length > 0)) throw ConfigError(where + ".wear_length: must be > 0");
  return p;
}

double worn_radius(const PairConstants& c, const ContactState& s, double normal_force, double ds,
                   const AbrasionParams& p) {
  if (!s.sliding || !(normal_force > 0) || !(c.beta > 0) || !(s.radius > 0)) return s.radius;
  return s.radius * std::exp(ds / p.wear_length);
}

}  // namespace ballast::dem
