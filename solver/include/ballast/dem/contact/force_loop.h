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
template <class T>
inline VecOf<T> incident_velocity(const VecOf<T>& v1, const VecOf<T>& w1, const T& r1, const VecOf<T>& v2,
                                  const VecOf<T>& w2, const T& r2, const T& overlap, const VecOf<T>& n) {
  const T alpha = (r1 + r2) / (r1 + r2 - overlap);
  return (v2 - v1) * alpha + num::cross(w2, VecOf<T>(-r2 * n)) - num::cross(w1, VecOf<T>(r1 * n));
}

// v_rel is the ratcheting-free relative velocity, dv = v2 - v1 the plain one: YADE 2023.02a's HM
// dashpot takes n . dv (tests/solver/laws/README.md, found by the YADE oracle). old_normal is the
// contact's normal of the previous step, zero for a new contact (which has no frame to rotate from).
template <class T>
inline void fill_kinematics(ContactInputOf<T>& in, const VecOf<T>& old_normal, const VecOf<T>& v_rel,
                            const VecOf<T>& dv, const VecOf<T>& w1, const VecOf<T>& w2, double dt) {
  const auto touched = num::squared_norm(old_normal) > 0;
  in.tilt_axis = num::select(touched, num::cross(old_normal, in.normal), zero_vector<T>());
  in.twist_axis = num::select(touched, VecOf<T>(T(0.5 * dt * num::dot(old_normal, VecOf<T>(w1 + w2))) * old_normal),
                              zero_vector<T>());
  in.normal_velocity = num::dot(in.normal, dv);
  in.tangential_velocity = v_rel - num::dot(in.normal, v_rel) * in.normal;
  in.shear_increment = in.tangential_velocity * T(dt);
}

template <class T>
inline T reduced_mass(const T& inverse_mass1, const T& inverse_mass2) {
  const T sum = inverse_mass1 + inverse_mass2;
  return num::select(sum > 0, T(1.0 / sum), T(0));
}

// Lane l of a pack of contacts takes its vector from entry at(l) of an array.
template <class F>
inline V3<Pack> pack3_of(F&& at) {
  return {from_lanes<Pack>([&](std::size_t l) { return at(l).x(); }),
          from_lanes<Pack>([&](std::size_t l) { return at(l).y(); }),
          from_lanes<Pack>([&](std::size_t l) { return at(l).z(); })};
}
// Lane l takes a[index[l]].
inline Pack gather(const double* a, const std::uint32_t* index) {
  return from_lanes<Pack>([&](std::size_t l) { return a[index[l]]; });
}
inline V3<Pack> gather(const Vec3* a, const std::uint32_t* index) {
  return pack3_of([&](std::size_t l) -> const Vec3& { return a[index[l]]; });
}

// Every field of PairConstants with its field in the pack form, for code that copies all of them.
template <class F>
inline void each_constant(F&& f) {
  using C = PairConstants;
  using P = PairConstantsOf<Pack>;
  f(&C::e_star, &P::e_star), f(&C::g_star, &P::g_star), f(&C::kso, &P::kso), f(&C::kno, &P::kno);
  f(&C::r0, &P::r0), f(&C::mu0, &P::mu0), f(&C::c1, &P::c1), f(&C::c2, &P::c2);
  f(&C::sigma_max, &P::sigma_max), f(&C::beta, &P::beta), f(&C::damping_n, &P::damping_n);
  f(&C::damping_s, &P::damping_s);
}

// The constants of the pairs of types type[0..pack_width): one load each where all share a type,
// as the pairs of one material usually do.
inline PairConstantsOf<Pack> constants_of(std::span<const PairConstants> table,
                                          const std::uint32_t* type) {
  PairConstantsOf<Pack> c;
  bool one_type = true;
  for (std::size_t l = 1; l < pack_width; ++l) one_type &= type[l] == type[0];
  each_constant([&](double PairConstants::*from, Pack PairConstantsOf<Pack>::*to) {
    c.*to = one_type ? Pack(table[type[0]].*from) : from_lanes<Pack>([&](std::size_t l) { return table[type[l]].*from; });
  });
  return c;
}

// The histories of pairs P[0..pack_width) as a pack, and lane l of one back into pair p's history
// with the normal of this step (the rolling moment is a modifier's, left alone).
inline ContactStateOf<Pack> state_pack(const PairList& pl, const std::uint32_t* P) {
  const auto state = [&](std::size_t l) -> const ContactState& { return pl.state[P[l]]; };
  ContactStateOf<Pack> st;
  st.shear_force = pack3_of([&](std::size_t l) -> const Vec3& { return state(l).shear_force; });
  st.normal = pack3_of([&](std::size_t l) -> const Vec3& { return state(l).normal; });
  st.radius = from_lanes<Pack>([&](std::size_t l) { return state(l).radius; });
  st.mu = from_lanes<Pack>([&](std::size_t l) { return state(l).mu; });
  st.yielding = from_lanes<Pack>([&](std::size_t l) { return state(l).yielding; }) != 0;
  st.sliding = from_lanes<Pack>([&](std::size_t l) { return state(l).sliding; }) != 0;
  return st;
}
inline void keep_lane(ContactState& kept, const ContactStateOf<Pack>& st, const V3<Pack>& normal, std::size_t l) {
  kept.shear_force = lane_of(st.shear_force, l);
  kept.normal = lane_of(normal, l);
  kept.radius = st.radius[l];
  kept.mu = st.mu[l];
  kept.yielding = st.yielding[l];
  kept.sliding = st.sliding[l];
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

// Where thread t of `threads` starts: at the list's balance boundary t of its cost where it has one
// (and balancing by cost is on), else of its pairs.
inline std::size_t thread_start(const PairList& pl, std::size_t t, std::size_t threads) {
  const std::size_t n = pl.size();
  if (pl.cost.size() != n + 1 || !parallel_thresholds().balance_by_cost) return row_start(pl, pl.balance.start(n, t, threads));
  const std::uint64_t share = pl.balance.start(pl.cost.back(), t, threads);
  const auto at = std::lower_bound(pl.cost.begin(), pl.cost.end(), share);
  return row_start(pl, std::min(n, static_cast<std::size_t>(at - pl.cost.begin())));
}

}  // namespace detail

template <class Law>
void LawForceLoop<Law>::sphere_pairs(const ForceContext& ctx, PairList& pl) const {
  const Spheres& s = ctx.spheres;
  const std::size_t n = pl.size();
  pl.row_force.resize(s.size(), Vec3::Zero());
  pl.row_torque.resize(s.size(), Vec3::Zero());
  const bool by_second = pl.second_slot.size() == n;  // a list made by hand may have no such order
  // flatten: every helper of the pass inlines into it (GCC left the pack gathers as calls, which
  // made the lanes no faster than one contact at a time).
  const bool team = static_cast<std::ptrdiff_t>(n) >= parallel_thresholds().pairs;
  on_balanced_team(team, pl.balance, [&](std::size_t t, std::size_t threads) __attribute__((flatten)) {
    const std::size_t begin = detail::thread_start(pl, t, threads), end = detail::thread_start(pl, t + 1, threads);
    if (begin < end) {
      // Rows are summed in list order, from zero; this thread's rows are whole, so it zeroes them.
      std::fill(pl.row_force.begin() + pl.first[begin], pl.row_force.begin() + pl.first[end - 1] + 1, Vec3::Zero());
      std::fill(pl.row_torque.begin() + pl.first[begin], pl.row_torque.begin() + pl.first[end - 1] + 1, Vec3::Zero());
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
        // The touching pairs go through the law pack_width at a time, one per lane; a last pack
        // short of pairs repeats its last pair in the spare lanes and drops what they give.
        for (std::size_t h0 = 0; h0 < found; h0 += pack_width) {
          const std::size_t k = std::min(pack_width, found - h0);
          std::uint32_t P[pack_width], I[pack_width], J[pack_width], type[pack_width];
          for (std::size_t l = 0; l < pack_width; ++l) {
            P[l] = hits[h0 + std::min(l, k - 1)];
            I[l] = pl.first[P[l]];
            J[l] = pl.second[P[l]];
            type[l] = pl.type[P[l]];
          }
          const Pack r1 = detail::gather(s.radius.data(), I), r2 = detail::gather(s.radius.data(), J);
          const V3<Pack> d = detail::gather(s.position.data(), J) - detail::gather(s.position.data(), I);
          const Pack dist = num::sqrt(num::squared_norm(d));
          ContactInputOf<Pack> in;
          in.overlap = r1 + r2 - dist;
          in.normal = d / dist;
          ContactStateOf<Pack> st = detail::state_pack(pl, P);
          // YADE's operations in YADE's order: flags that sit on a threshold (sliding at a new
          // contact, yielding exactly at sigma_max) then fall the same way.
          const V3<Pack> v1 = detail::gather(s.velocity.data(), I), v2 = detail::gather(s.velocity.data(), J);
          const V3<Pack> w1 = detail::gather(s.angular_velocity.data(), I);
          const V3<Pack> w2 = detail::gather(s.angular_velocity.data(), J);
          const V3<Pack> v_rel = detail::incident_velocity(v1, w1, r1, v2, w2, r2, in.overlap, in.normal);
          detail::fill_kinematics(in, st.normal, v_rel, v2 - v1, w1, w2, ctx.dt);
          in.reduced_mass =
              detail::reduced_mass(detail::gather(s.inverse_mass.data(), I), detail::gather(s.inverse_mass.data(), J));
          const ContactOutputOf<Pack> out = Law::evaluate(detail::constants_of(ctx.constants, type), in, st, params_);
          const V3<Pack> f = -(out.normal_force * in.normal + out.shear_force);
          const V3<Pack> nf = num::cross(in.normal, f);
          const V3<Pack> torque_first = (r1 - 0.5 * in.overlap) * nf, torque_second = (r2 - 0.5 * in.overlap) * nf;
          for (std::size_t l = 0; l < k; ++l) {
            const std::size_t p = P[l];
            ContactState& kept = pl.state[p];
            if (in.overlap[l] < 0) {
              if (in_contact(kept)) {  // YADE erases the interaction and its history
                kept = ContactState{};
                detail::clear_slot(pl, p);
              }
              pl.touching[p] = 0;
              continue;
            }
            detail::keep_lane(kept, st, in.normal, l);
            const Vec3 fl = lane_of(f, l), tl = lane_of(torque_second, l);
            if (by_second) {
              pl.force_by_second[pl.second_slot[p]] = fl;
              pl.torque_by_second[pl.second_slot[p]] = tl;
            } else {
              pl.force[p] = fl;
              pl.torque_second[p] = tl;
            }
            pl.normal_force[p] = out.normal_force[l];
            pl.normal_stiffness[p] = out.kn[l];
            pl.touching[p] = 1;
            pl.row_force[I[l]] += fl;
            pl.row_torque[I[l]] += lane_of(torque_first, l);
          }
        }
      }
    }
  });
}

template <class Law>
void LawForceLoop<Law>::wall_pairs(const ForceContext& ctx, PairList& pl) const {
  const Spheres& s = ctx.spheres;
  const auto n = static_cast<std::ptrdiff_t>(pl.size());
  // Every listed wall pair computes its gap (no cheap test rejects it, as for sphere pairs), so the
  // pass is body-sized work. On one thread, dem-bench's 2-thread run spent 5 % of its time in it with
  // the second thread waiting. The gaps are found pair by pair; the touching pairs then go through
  // the law a pack at a time, as in the sphere pass.
  const bool shared = n >= parallel_thresholds().bodies;
  for_balanced_shares(n, shared, pl.balance, [&](std::ptrdiff_t begin, std::ptrdiff_t end) __attribute__((flatten)) {
    constexpr std::size_t block = 256;
    std::uint32_t hits[block];
    double overlap[block], distance[block];
    Vec3 normal[block], wall_velocity[block];
    for (std::ptrdiff_t b = begin; b < end; b += block) {
      const std::ptrdiff_t e = std::min<std::ptrdiff_t>(end, b + block);
      std::size_t found = 0;
      for (std::ptrdiff_t p = b; p < e; ++p) {
        const PlacedWall& w = ctx.walls[pl.first[p]];
        const std::uint32_t k = pl.second[p];
        const WallGap gap = wall_gap(w, s.position[k], s.radius[k]);
        if (!gap.valid || gap.overlap < 0) {
          ContactState& st = pl.state[p];
          if (in_contact(st)) {  // the contact ends, and its history with it
            st = ContactState{};
            detail::clear_slot(pl, p);
          }
          continue;
        }
        hits[found] = static_cast<std::uint32_t>(p);
        overlap[found] = gap.overlap;
        distance[found] = gap.distance;
        normal[found] = gap.normal;
        wall_velocity[found] = wall_velocity_at(w, s.position[k] - gap.distance * gap.normal);
        ++found;
      }
      for (std::size_t h0 = 0; h0 < found; h0 += pack_width) {
        const std::size_t k = std::min(pack_width, found - h0);
        std::uint32_t H[pack_width], P[pack_width], K[pack_width], type[pack_width];
        for (std::size_t l = 0; l < pack_width; ++l) {
          H[l] = static_cast<std::uint32_t>(h0 + std::min(l, k - 1));
          P[l] = hits[H[l]];
          K[l] = pl.second[P[l]];
          type[l] = pl.type[P[l]];
        }
        ContactInputOf<Pack> in;
        in.overlap = detail::gather(overlap, H);
        in.normal = detail::gather(normal, H);
        const Pack r = detail::gather(s.radius.data(), K);
        const V3<Pack> v = detail::gather(s.velocity.data(), K), w = detail::gather(s.angular_velocity.data(), K);
        const V3<Pack> wall_v = detail::gather(wall_velocity, H);
        ContactStateOf<Pack> st = detail::state_pack(pl, P);
        const V3<Pack> v_rel = detail::incident_velocity(wall_v, zero_vector<Pack>(), Pack(hertzian_wall_factor * r), v,
                                                         w, r, in.overlap, in.normal);
        detail::fill_kinematics(in, st.normal, v_rel, v - wall_v, zero_vector<Pack>(), w, ctx.dt);
        in.reduced_mass = detail::reduced_mass(Pack(0.0), detail::gather(s.inverse_mass.data(), K));
        const ContactOutputOf<Pack> out = Law::evaluate(detail::constants_of(ctx.constants, type), in, st, params_);
        const V3<Pack> f = -(out.normal_force * in.normal + out.shear_force);
        const V3<Pack> torque = detail::gather(distance, H) * num::cross(in.normal, f);
        for (std::size_t l = 0; l < k; ++l) {
          const std::size_t p = P[l];
          detail::keep_lane(pl.state[p], st, in.normal, l);
          pl.force[p] = lane_of(f, l);
          pl.torque_second[p] = lane_of(torque, l);
          pl.normal_force[p] = out.normal_force[l];
          pl.normal_stiffness[p] = out.kn[l];
        }
      }
    }
  });
}

template <class Law>
std::unique_ptr<ForceLoop> make_law_force_loop(const nlohmann::json& params, const std::string& where) {
  return std::make_unique<LawForceLoop<Law>>(Law::parse(params, where));
}

}  // namespace ballast::dem
