#pragma once
// Candidate pairs from the neighbour search with their contact history and the forces of the last
// evaluation, one array per field. Sphere pairs are sorted by (first, second) with first < second;
// wall pairs hold the wall in `first` and the sphere in `second` and are sorted by (second, first).
// The sort order fixes the order in which forces are summed, so results do not depend on threads.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ballast/dem/contact_law.h"
#include "ballast/dem/share_balance.h"

namespace ballast::dem {

// A zero normal marks "no contact": the pair is a neighbour, but its history is empty.
inline bool in_contact(const ContactState& s) { return s.normal.squaredNorm() > 0; }

struct PairList {
  std::vector<std::uint32_t> first, second;
  std::vector<std::uint32_t> type;       // index into the pair-constant table
  std::vector<ContactState> state;
  // Last force evaluation; zero where the pair does not touch. A list with an order by second
  // sphere (below) keeps f and torque_second there alone and leaves these two zero: force_at and
  // torque_second_at read either.
  std::vector<Vec3> force;               // N, on body `first` (YADE's f); body `second` gets -f
  std::vector<Vec3> torque_second;       // N m, on body `second` about its centre
  std::vector<double> normal_force;      // N, >= 0
  std::vector<double> normal_stiffness;  // N/m, the law's kn
  // Sphere pairs only, per sphere s with pairs whose first is s: the sums of f and of the torques
  // on s over those pairs, in list order. The contact pass sums each such row as it goes (a thread
  // owns whole rows), so the per-sphere gather reads one entry instead of the row. A sphere without
  // pairs as first has zero sums: the entries start at zero with each list and only rows are written.
  std::vector<Vec3> row_force, row_torque;
  // Sphere pairs only, both set from the states when the list is built (mark_contacts):
  // touching[p] is in_contact(state[p]) kept by the contact pass, so that it skips a distant pair
  // without reading its history; cost[p] is the estimated cost of pairs [0, p) of the contact pass
  // (a touching pair costs several times a listed one). Threads split the pass at equal cost, not
  // at equal pair counts: pairs are in sphere order, spheres were made layer by layer, so the
  // lower, denser part of a packing holds most contacts (59 % of them in the first half of the
  // benchmark packing's list). Empty cost: split at equal counts. The split never changes a result.
  std::vector<std::uint8_t> touching;
  std::vector<std::uint32_t> cost;
  // How threads split the contact pass over that cost (or over pair counts), moved by the clock.
  ShareBalance balance;
  // Sphere pairs only: f and torque_second at slot second_slot[p] of the order by second sphere
  // (Incidence::second_pairs), so that the per-sphere gather reads its pairs in sequence instead of
  // jumping through the list (on dem-bench's packing those jumps were a third of the gather). Zero
  // where the pair does not touch. Written there only: a second copy in list order cost 1-2 % of a
  // step.
  std::vector<std::uint32_t> second_slot;
  std::vector<Vec3> force_by_second, torque_by_second;

  std::size_t size() const { return first.size(); }
  void resize(std::size_t n) {
    first.resize(n);
    second.resize(n);
    type.resize(n);
    state.resize(n);
    force.assign(n, Vec3::Zero());
    torque_second.assign(n, Vec3::Zero());
    normal_force.assign(n, 0.0);
    normal_stiffness.assign(n, 0.0);
    touching.assign(n, 0);
    row_force.clear();
    row_torque.clear();
    cost.clear();
    second_slot.clear();
    force_by_second.clear();
    torque_by_second.clear();
  }
  const Vec3& force_at(std::size_t p) const {
    return second_slot.empty() ? force[p] : force_by_second[second_slot[p]];
  }
  const Vec3& torque_second_at(std::size_t p) const {
    return second_slot.empty() ? torque_second[p] : torque_by_second[second_slot[p]];
  }
  // The torque on `second` of pair p changes (modifiers that add a moment).
  void add_torque_second(std::size_t p, const Vec3& m) {
    if (second_slot.empty()) torque_second[p] += m;
    else torque_by_second[second_slot[p]] += m;
  }
};

// Which pairs touch each sphere, for the per-sphere gather. Built with the lists.
struct Incidence {
  std::vector<std::uint32_t> first_begin;    // sphere pairs p in [first_begin[s], first_begin[s+1]) have first == s
  std::vector<std::uint32_t> second_begin;   // second_pairs[second_begin[s] .. second_begin[s+1]) have second == s
  std::vector<std::uint32_t> second_pairs;   // sphere-pair indices, ascending within a sphere
  std::vector<std::uint32_t> wall_begin;     // wall pairs [wall_begin[s], wall_begin[s+1]) have second == s
};

}  // namespace ballast::dem
