#include "ballast/dem/modifiers/rolling_resistance.h"

#include "ballast/dem/law_registry.h"
#include "ballast/dem/laws/law_options.h"
#include "ballast/dem/modifiers/modifier_loop.h"

namespace ballast::dem {
namespace {

class RollingResistanceLoop final : public ModifierLoop {
 public:
  RollingResistanceLoop(std::unique_ptr<ForceLoop> base, const RollingParams& p)
      : ModifierLoop(std::move(base)), params_(p) {}

 private:
  // Threads split the list at row starts as the law's pass does, so each owns whole rows and adds to
  // their row torques alone, in list order.
  void after_sphere_pairs(const ForceContext& ctx, PairList& pl) const override {
    const Spheres& s = ctx.spheres;
    const std::size_t n = pl.size();
    on_team(static_cast<std::ptrdiff_t>(n) >= parallel_thresholds().pairs, [&](std::size_t t, std::size_t threads) {
      const std::size_t end = detail::thread_start(pl, t + 1, threads);
      for (std::size_t p = detail::thread_start(pl, t, threads); p < end; ++p) {
        if (!pl.touching[p]) continue;
        const std::uint32_t i = pl.first[p], j = pl.second[p];
        const Vec3 m = step(ctx, pl, p, s.angular_velocity[i] - s.angular_velocity[j]);
        pl.row_torque[i] += m;
        pl.add_torque_second(p, -m);
      }
    });
  }

  // The wall is body 1 and does not turn; its moment is not recorded.
  void after_wall_pairs(const ForceContext& ctx, PairList& pl) const override {
    const auto n = static_cast<std::ptrdiff_t>(pl.size());
    for_shares(n, n >= parallel_thresholds().pairs, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t p = begin; p < end; ++p) {
        if (!in_contact(pl.state[p])) continue;
        pl.torque_second[p] -= step(ctx, pl, static_cast<std::size_t>(p), -ctx.spheres.angular_velocity[pl.second[p]]);
      }
    });
  }

  Vec3 step(const ForceContext& ctx, PairList& pl, std::size_t p, const Vec3& relative) const {
    ContactState& st = pl.state[p];
    st.rolling_moment = rolling_moment(st.rolling_moment, st.normal, relative, pl.normal_stiffness[p],
                                       ctx.constants[pl.type[p]].r0, pl.normal_force[p], ctx.dt, params_);
    return st.rolling_moment;
  }

  RollingParams params_;
};

std::unique_ptr<ForceLoop> wrap(std::unique_ptr<ForceLoop> base, const nlohmann::json& options, const std::string& where) {
  return std::make_unique<RollingResistanceLoop>(std::move(base), parse_rolling(options, where));
}

[[maybe_unused]] const bool registered = register_law_modifier("rolling_resistance", &wrap);

}  // namespace

RollingParams parse_rolling(const nlohmann::json& j, const std::string& where) {
  check_options(j, "rolling_resistance", {"coefficient", "stiffness_factor"}, where);
  if (!j.contains("coefficient")) throw ConfigError(where + ".coefficient: required by 'rolling_resistance'");
  RollingParams p;
  p.coefficient = option_in(j, "coefficient", where, 0, 0.4);
  if (j.contains("stiffness_factor")) p.stiffness_factor = option_in(j, "stiffness_factor", where, 0.01, 2.25);
  return p;
}

Vec3 rolling_moment(const Vec3& previous, const Vec3& normal, const Vec3& relative_angular_velocity, double kn,
                    double radius, double normal_force, double dt, const RollingParams& p) {
  if (!(normal_force > 0)) return Vec3::Zero();
  const Vec3 turn = relative_angular_velocity - normal.dot(relative_angular_velocity) * normal;
  const double kr = p.stiffness_factor * p.coefficient * p.coefficient * radius * radius * kn;
  Vec3 m = previous - normal.dot(previous) * normal - kr * dt * turn;
  const double cap = p.coefficient * radius * normal_force, size = m.norm();
  if (size > cap) m *= cap / size;
  return m;
}

}  // namespace ballast::dem
