#pragma once
// The contact-force pass of one step. ForceLoop is what the engine calls (once per step, virtual);
// LawForceLoop<Law> is the loop itself, a template so that Law::evaluate inlines into it. Each pair
// writes only its own slots, so the pass is race-free with any number of threads.
//
// Geometry is YADE's ScGeom (Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom with hertzian=True):
// overlap, normal from body 1 to body 2, contact point in the middle of the overlap (on the wall for
// a wall), the ratcheting-free relative velocity with YADE's factor (R1+R2)/(R1+R2-delta), and the
// tilt and twist axes from the previous step's normal. A pair becomes a contact when it touches
// (YADE 2023.02a: (R1+R2)^2 - d^2 >= 0, a wall at zero gap) and ends when the overlap is negative.
#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "ballast/config.h"
#include "ballast/dem/contact/pair_list.h"
#include "ballast/dem/contact/pair_table.h"
#include "ballast/dem/contact/wall_geometry.h"
#include "ballast/dem/contact_law.h"
#include "ballast/dem/model/spheres.h"
#include "ballast/dem/parallel.h"

namespace ballast::dem {

struct ForceContext {
  const Spheres& spheres;
  std::span<const PlacedWall> walls;
  std::span<const PairConstants> constants;
  double dt;
};

class ForceLoop {
 public:
  virtual ~ForceLoop() = default;
  virtual const char* law() const = 0;
  virtual PairConstants combine(const Material& a, const Material& b, double r0) const = 0;
  virtual void sphere_pairs(const ForceContext& ctx, PairList& pairs) const = 0;
  virtual void wall_pairs(const ForceContext& ctx, PairList& pairs) const = 0;
};

namespace detail {

// A pair that is not a contact keeps zero slots: cleared once when its contact ends, then left alone.
inline void clear_slot(PairList& pl, std::size_t p) {
  pl.force[p].setZero();
  pl.torque_second[p].setZero();
  pl.normal_force[p] = 0;
  pl.normal_stiffness[p] = 0;
  if (pl.second_slot.empty()) return;
  pl.force_by_second[pl.second_slot[p]].setZero();
  pl.torque_by_second[pl.second_slot[p]].setZero();
}

// Relative velocity of body 2 with respect to body 1 (ScGeom::getIncidentVel, avoidGranularRatcheting).
inline Vec3 incident_velocity(const Vec3& v1, const Vec3& w1, double r1, const Vec3& v2, const Vec3& w2,
                              double r2, double overlap, const Vec3& n) {
  const double alpha = (r1 + r2) / (r1 + r2 - overlap);
  return (v2 - v1) * alpha + w2.cross(-r2 * n) - w1.cross(r1 * n);
}

// v_rel is the ratcheting-free relative velocity, dv = v2 - v1 the plain one: YADE 2023.02a's HM
// dashpot takes n . dv (tests/solver/laws/README.md, found by the YADE oracle).
inline void fill_kinematics(ContactInput& in, const ContactState& s, const Vec3& v_rel, const Vec3& dv,
                            const Vec3& w1, const Vec3& w2, double dt) {
  if (in_contact(s)) {
    in.tilt_axis = s.normal.cross(in.normal);
    in.twist_axis = (0.5 * dt * s.normal.dot(w1 + w2)) * s.normal;
  }
  in.normal_velocity = in.normal.dot(dv);
  in.tangential_velocity = v_rel - in.normal.dot(v_rel) * in.normal;
  in.shear_increment = in.tangential_velocity * dt;
}

inline double reduced_mass(double inverse_mass1, double inverse_mass2) {
  const double sum = inverse_mass1 + inverse_mass2;
  return sum > 0 ? 1.0 / sum : 0.0;
}

}  // namespace detail

template <class Law>
class LawForceLoop final : public ForceLoop {
 public:
  explicit LawForceLoop(typename Law::Params params) : params_(std::move(params)) {}
  const char* law() const override { return Law::name; }
  PairConstants combine(const Material& a, const Material& b, double r0) const override {
    return Law::combine(a, b, r0, params_);
  }
  void sphere_pairs(const ForceContext& ctx, PairList& pl) const override;
  void wall_pairs(const ForceContext& ctx, PairList& pl) const override;

 private:
  typename Law::Params params_;
};

namespace detail {

// The first pair of the row that holds pair q (or q itself at a row start): thread ranges start there.
inline std::size_t row_start(const PairList& pl, std::size_t q) {
  while (q > 0 && q < pl.size() && pl.first[q] == pl.first[q - 1]) ++q;
  return q;
}

// Where thread t of `threads` starts: at the t-th equal share of the list's cost where it has one
// (and balancing by cost is on), else at the t-th equal share of its pairs.
inline std::size_t thread_start(const PairList& pl, std::size_t t, std::size_t threads) {
  const std::size_t n = pl.size();
  if (pl.cost.size() != n + 1 || !parallel_thresholds().balance_by_cost) return row_start(pl, n * t / threads);
  const std::uint64_t share = static_cast<std::uint64_t>(pl.cost.back()) * t / threads;
  const auto at = std::lower_bound(pl.cost.begin(), pl.cost.end(), share);
  return row_start(pl, std::min(n, static_cast<std::size_t>(at - pl.cost.begin())));
}

}  // namespace detail

template <class Law>
void LawForceLoop<Law>::sphere_pairs(const ForceContext& ctx, PairList& pl) const {
  const Spheres& s = ctx.spheres;
  const std::size_t n = pl.size();
  pl.row_force.resize(s.size());
  pl.row_torque.resize(s.size());
  const bool by_second = pl.second_slot.size() == n;  // a list made by hand may have no such order
  on_team(static_cast<std::ptrdiff_t>(n) >= parallel_thresholds().pairs, [&](std::size_t t, std::size_t threads) {
    const std::size_t begin = detail::thread_start(pl, t, threads), end = detail::thread_start(pl, t + 1, threads);
    if (begin < end) {
      // Rows are summed in list order; a row without a touching pair sums to zero. `row` is the
      // sphere whose row is being summed; moving on to sphere `next` writes it and zeroes the rows
      // in between (all of them this thread's, as its pairs are whole rows).
      Vec3 row_force = Vec3::Zero(), row_torque = Vec3::Zero();
      std::uint32_t row = pl.first[begin];
      const auto move_to_row = [&](std::uint32_t next) {
        pl.row_force[row] = row_force;
        pl.row_torque[row] = row_torque;
        row_force.setZero();
        row_torque.setZero();
        for (std::uint32_t r = row + 1; r < next; ++r) {
          pl.row_force[r].setZero();
          pl.row_torque[r].setZero();
        }
        row = next;
      };
      // Most listed pairs neither touch nor touched: they need no square root and no read of their
      // history. Which ones do is found first, for a block of pairs at a time and without a branch
      // (whether a pair touches is as good as random to the branch predictor), then only those are
      // evaluated. The factor keeps touching pairs on YADE's exact test.
      constexpr std::size_t block = 256;
      std::uint32_t hits[block];
      for (std::size_t b = begin; b < end; b += block) {
        const std::size_t e = std::min(end, b + block);
        std::size_t found = 0;
        for (std::size_t p = b; p < e; ++p) {
          const std::uint32_t i = pl.first[p], j = pl.second[p];
          const double reach = s.radius[i] + s.radius[j];
          hits[found] = static_cast<std::uint32_t>(p);
          found += (pl.touching[p] != 0) | ((s.position[j] - s.position[i]).squaredNorm() <= reach * reach * (1 + 1e-9));
        }
        for (std::size_t h = 0; h < found; ++h) {
          const std::size_t p = hits[h];
          const std::uint32_t i = pl.first[p], j = pl.second[p];
          if (i != row) move_to_row(i);
          const Vec3 d = s.position[j] - s.position[i];
          const double r1 = s.radius[i], r2 = s.radius[j];
          ContactState& st = pl.state[p];
          const double dist = std::sqrt(d.squaredNorm());
          const double overlap = r1 + r2 - dist;
          if (overlap < 0) {
            if (in_contact(st)) {  // YADE erases the interaction and its history
              st = ContactState{};
              detail::clear_slot(pl, p);
            }
            pl.touching[p] = 0;
            continue;
          }
          // YADE's operations in YADE's order: flags that sit on a threshold (sliding at a new
          // contact, yielding exactly at sigma_max) then fall the same way.
          ContactInput in;
          in.overlap = overlap;
          in.normal = d / dist;
          const Vec3 v_rel = detail::incident_velocity(s.velocity[i], s.angular_velocity[i], r1, s.velocity[j],
                                                       s.angular_velocity[j], r2, in.overlap, in.normal);
          detail::fill_kinematics(in, st, v_rel, s.velocity[j] - s.velocity[i], s.angular_velocity[i],
                                  s.angular_velocity[j], ctx.dt);
          in.reduced_mass = detail::reduced_mass(s.inverse_mass[i], s.inverse_mass[j]);
          const ContactOutput out = Law::evaluate(ctx.constants[pl.type[p]], in, st, params_);
          st.normal = in.normal;
          const Vec3 f = -(out.normal_force * in.normal + out.shear_force);
          const Vec3 nf = in.normal.cross(f);
          const Vec3 torque_second = (r2 - 0.5 * in.overlap) * nf;
          pl.force[p] = f;
          pl.torque_second[p] = torque_second;
          if (by_second) {
            pl.force_by_second[pl.second_slot[p]] = f;
            pl.torque_by_second[pl.second_slot[p]] = torque_second;
          }
          pl.normal_force[p] = out.normal_force;
          pl.normal_stiffness[p] = out.kn;
          pl.touching[p] = 1;
          row_force += f;
          row_torque += (r1 - 0.5 * in.overlap) * nf;
        }
      }
      move_to_row(pl.first[end - 1] + 1);
    }
  });
}

template <class Law>
void LawForceLoop<Law>::wall_pairs(const ForceContext& ctx, PairList& pl) const {
  const Spheres& s = ctx.spheres;
  const auto n = static_cast<std::ptrdiff_t>(pl.size());
  // Every listed wall pair computes its gap (no cheap test rejects it, as for sphere pairs), so the
  // pass is body-sized work. On one thread, dem-bench's 2-thread run spent 5 % of its time in it with
  // the second thread waiting.
  for_shares(n, n >= parallel_thresholds().bodies, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t p = begin; p < end; ++p) {
      const PlacedWall& w = ctx.walls[pl.first[p]];
      const std::uint32_t k = pl.second[p];
      ContactState& st = pl.state[p];
      const double r = s.radius[k];
      const WallGap gap = wall_gap(w, s.position[k], r);
      if (!gap.valid || gap.overlap < 0) {
        if (in_contact(st)) {  // the contact ends, and its history with it
          st = ContactState{};
          detail::clear_slot(pl, p);
        }
        continue;
      }
      ContactInput in;
      in.overlap = gap.overlap;
      in.normal = gap.normal;
      const Vec3 wall_velocity = wall_velocity_at(w, s.position[k] - gap.distance * gap.normal);
      const Vec3 v_rel = detail::incident_velocity(wall_velocity, Vec3::Zero(), hertzian_wall_factor * r,
                                                   s.velocity[k], s.angular_velocity[k], r, in.overlap,
                                                   in.normal);
      detail::fill_kinematics(in, st, v_rel, s.velocity[k] - wall_velocity, Vec3::Zero(), s.angular_velocity[k], ctx.dt);
      in.reduced_mass = detail::reduced_mass(0.0, s.inverse_mass[k]);
      const ContactOutput out = Law::evaluate(ctx.constants[pl.type[p]], in, st, params_);
      st.normal = in.normal;
      const Vec3 f = -(out.normal_force * in.normal + out.shear_force);
      pl.force[p] = f;
      pl.torque_second[p] = gap.distance * in.normal.cross(f);
      pl.normal_force[p] = out.normal_force;
      pl.normal_stiffness[p] = out.kn;
    }
  });
}

template <class Law>
std::unique_ptr<ForceLoop> make_law_force_loop(const nlohmann::json& params, const std::string& where) {
  return std::make_unique<LawForceLoop<Law>>(Law::parse(params, where));
}

}  // namespace ballast::dem
