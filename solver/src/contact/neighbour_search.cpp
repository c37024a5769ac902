#include "ballast/dem/contact/neighbour_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <omp.h>

#include "ballast/dem/parallel.h"

namespace ballast::dem {
namespace {

struct Grid {
  Vec3 origin;
  double cell = 1;
  std::array<std::int64_t, 3> dims{1, 1, 1};
  std::vector<std::uint32_t> cell_begin;  // CSR over cells
  std::vector<std::uint32_t> members;     // sphere indices, ascending within a cell

  std::array<std::int64_t, 3> coords(const Vec3& x) const {
    std::array<std::int64_t, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp<std::int64_t>(static_cast<std::int64_t>((x[a] - origin[a]) / cell), 0, dims[a] - 1);
    return c;
  }
  std::int64_t index(const std::array<std::int64_t, 3>& c) const { return (c[2] * dims[1] + c[1]) * dims[0] + c[0]; }
};

Grid bin(const Spheres& s, double skin) {
  Grid g;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  double r_max = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    lo = lo.cwiseMin(s.position[k]);
    hi = hi.cwiseMax(s.position[k]);
    r_max = std::max(r_max, s.radius[k]);
  }
  g.origin = lo;
  g.cell = 2.0 * r_max + skin;
  // A sphere that flew far away must not blow up the grid: beyond ~8 cells per sphere, grow the cells.
  const double cap = 8.0 * static_cast<double>(s.size()) + 27.0;
  for (;;) {
    double cells = 1;
    for (int a = 0; a < 3; ++a) {
      g.dims[a] = static_cast<std::int64_t>((hi[a] - lo[a]) / g.cell) + 1;
      cells *= static_cast<double>(g.dims[a]);
    }
    if (cells <= cap) break;
    g.cell *= 2.0;
  }
  const auto n_cells = static_cast<std::size_t>(g.dims[0] * g.dims[1] * g.dims[2]);
  std::vector<std::uint32_t> cell_of(s.size());
  g.cell_begin.assign(n_cells + 1, 0);
  for (std::size_t k = 0; k < s.size(); ++k) {
    cell_of[k] = static_cast<std::uint32_t>(g.index(g.coords(s.position[k])));
    ++g.cell_begin[cell_of[k] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) g.cell_begin[c + 1] += g.cell_begin[c];
  g.members.resize(s.size());
  std::vector<std::uint32_t> fill(g.cell_begin.begin(), g.cell_begin.end() - 1);
  for (std::size_t k = 0; k < s.size(); ++k) g.members[fill[cell_of[k]]++] = static_cast<std::uint32_t>(k);
  return g;
}

struct Candidate {
  std::uint32_t first, second;
};

// Sphere pairs (i < j) in (i, j) order; each thread lists a contiguous range of i, so joining the
// threads' lists in thread order keeps the order without a global sort.
std::vector<Candidate> sphere_candidates(const Spheres& s, const Grid& g, double skin) {
  const std::size_t n = s.size();
  const bool parallel = static_cast<std::ptrdiff_t>(n) >= parallel_thresholds().bodies;
  std::vector<std::vector<Candidate>> parts(parallel ? static_cast<std::size_t>(omp_get_max_threads()) : 1);
  // The team may be smaller than asked for (inside another parallel region it is one thread): the
  // ranges follow the team that runs, or spheres would go unlisted.
  on_team(parallel, [&](std::size_t t, std::size_t team) {
    const std::size_t begin = n * t / team, end = n * (t + 1) / team;
    std::vector<Candidate>& out = parts[t];
    std::vector<std::uint32_t> row;
    for (std::size_t i = begin; i < end; ++i) {
      row.clear();
      const Vec3& xi = s.position[i];
      const auto c = g.coords(xi);
      for (std::int64_t dz = -1; dz <= 1; ++dz)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
          for (std::int64_t dx = -1; dx <= 1; ++dx) {
            const std::array<std::int64_t, 3> nc{c[0] + dx, c[1] + dy, c[2] + dz};
            if (nc[0] < 0 || nc[1] < 0 || nc[2] < 0 || nc[0] >= g.dims[0] || nc[1] >= g.dims[1] || nc[2] >= g.dims[2])
              continue;
            const auto cell = static_cast<std::size_t>(g.index(nc));
            for (std::uint32_t q = g.cell_begin[cell]; q < g.cell_begin[cell + 1]; ++q) {
              const std::uint32_t j = g.members[q];
              if (j <= i || s.clump[j] == s.clump[i]) continue;
              const double reach = s.radius[i] + s.radius[j] + skin;
              if ((s.position[j] - xi).squaredNorm() < reach * reach) row.push_back(j);
            }
          }
      std::sort(row.begin(), row.end());
      for (std::uint32_t j : row) out.push_back({static_cast<std::uint32_t>(i), j});
    }
  });
  std::vector<Candidate> all;
  for (auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

// (wall, sphere) pairs in (sphere, wall) order.
std::vector<Candidate> wall_candidates(const Spheres& s, std::span<const PlacedWall> walls, double skin) {
  std::vector<Candidate> all;
  for (std::size_t k = 0; k < s.size(); ++k)
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const WallGap gap = wall_gap(walls[w], s.position[k], s.radius[k]);
      if (gap.valid && gap.overlap > -skin) all.push_back({static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(k)});
    }
  return all;
}

// The new list in candidate order, carrying type and history from the old list where the pair
// was listed before. `before` orders pairs the way both lists are sorted.
template <class Before>
PairList carry_over(const std::vector<Candidate>& cand, const PairList& old, const PairTypeFn& type_of,
                    Before before) {
  PairList out;
  out.resize(cand.size());
  std::size_t o = 0;
  for (std::size_t p = 0; p < cand.size(); ++p) {
    const Candidate c = cand[p];
    while (o < old.size() && before(Candidate{old.first[o], old.second[o]}, c)) ++o;
    out.first[p] = c.first;
    out.second[p] = c.second;
    if (o < old.size() && old.first[o] == c.first && old.second[o] == c.second) {
      out.type[p] = old.type[o];
      out.state[p] = old.state[o];
    } else {
      out.type[p] = type_of(c.first, c.second);
    }
  }
  return out;
}

}  // namespace

double largest_sphere_displacement(const Spheres& s, const NeighbourReference& ref) {
  if (ref.sphere_position.size() != s.size()) return std::numeric_limits<double>::infinity();
  const auto n = static_cast<std::ptrdiff_t>(s.size());
  return std::sqrt(max_over_shares(n, n >= parallel_thresholds().pairs, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    double d2 = 0;
    for (std::ptrdiff_t k = begin; k < end; ++k) d2 = std::max(d2, (s.position[k] - ref.sphere_position[k]).squaredNorm());
    return d2;
  }));
}

double largest_group_displacement(std::span<const WallGroup> groups, const NeighbourReference& ref) {
  if (ref.group_displacement.size() != groups.size()) return std::numeric_limits<double>::infinity();
  double d = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    double moved = (groups[g].displacement - ref.group_displacement[g]).norm();
    // A turning group's walls move by at most the angle turned times their reach.
    if (groups[g].seat && g < ref.group_orientation.size())
      moved += groups[g].orientation.angularDistance(ref.group_orientation[g]) * groups[g].seat->reach;
    d = std::max(d, moved);
  }
  return d;
}

void mark_contacts(PairList& spheres) {
  // On dem-bench's packing, weights 4 and 8 for a touching pair timed alike (1.06 x the equal-count
  // split on 2 threads, within the machine's noise of each other); 6 lies between.
  constexpr std::uint32_t listed_cost = 1, touching_cost = 6;
  spheres.touching.resize(spheres.size());
  spheres.cost.resize(spheres.size() + 1);
  spheres.cost[0] = 0;
  for (std::size_t p = 0; p < spheres.size(); ++p) {
    spheres.touching[p] = in_contact(spheres.state[p]);
    spheres.cost[p + 1] = spheres.cost[p] + (spheres.touching[p] ? touching_cost : listed_cost);
  }
}

Incidence build_incidence(const PairList& spheres, const PairList& walls, std::size_t n) {
  Incidence inc;
  inc.first_begin.assign(n + 1, 0);
  inc.second_begin.assign(n + 1, 0);
  inc.wall_begin.assign(n + 1, 0);
  for (std::size_t p = 0; p < spheres.size(); ++p) {
    ++inc.first_begin[spheres.first[p] + 1];
    ++inc.second_begin[spheres.second[p] + 1];
  }
  for (std::size_t p = 0; p < walls.size(); ++p) ++inc.wall_begin[walls.second[p] + 1];
  for (std::size_t k = 0; k < n; ++k) {
    inc.first_begin[k + 1] += inc.first_begin[k];
    inc.second_begin[k + 1] += inc.second_begin[k];
    inc.wall_begin[k + 1] += inc.wall_begin[k];
  }
  inc.second_pairs.resize(spheres.size());
  std::vector<std::uint32_t> fill(inc.second_begin.begin(), inc.second_begin.end() - 1);
  for (std::size_t p = 0; p < spheres.size(); ++p) inc.second_pairs[fill[spheres.second[p]]++] = static_cast<std::uint32_t>(p);
  return inc;
}

void order_by_second(PairList& spheres, const Incidence& inc) {
  const std::size_t n = spheres.size();
  spheres.second_slot.resize(n);
  spheres.force_by_second.resize(n);
  spheres.torque_by_second.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    const std::uint32_t p = inc.second_pairs[q];
    spheres.second_slot[p] = static_cast<std::uint32_t>(q);
    spheres.force_by_second[q] = spheres.force[p];
    spheres.torque_by_second[q] = spheres.torque_second[p];
  }
  std::fill(spheres.force.begin(), spheres.force.end(), Vec3::Zero());
  std::fill(spheres.torque_second.begin(), spheres.torque_second.end(), Vec3::Zero());
}

void index_lists(NeighbourLists& lists, std::size_t sphere_count) {
  mark_contacts(lists.spheres);
  lists.incidence = build_incidence(lists.spheres, lists.walls, sphere_count);
  order_by_second(lists.spheres, lists.incidence);
}

void rebuild_lists(const Spheres& spheres, std::span<const PlacedWall> walls,
                   std::span<const WallGroup> groups, double skin, const PairTypeFn& sphere_type,
                   const PairTypeFn& wall_type, NeighbourLists& lists) {
  // The new lists hold much the same work where it was: the splits carry over.
  const ShareBalance sphere_balance = lists.spheres.balance, wall_balance = lists.walls.balance;
  if (spheres.size() > 0) {
    const Grid grid = bin(spheres, skin);
    lists.spheres = carry_over(sphere_candidates(spheres, grid, skin), lists.spheres, sphere_type,
                               [](Candidate a, Candidate b) {
                                 return a.first < b.first || (a.first == b.first && a.second < b.second);
                               });
  } else {
    lists.spheres = PairList{};
  }
  lists.walls = carry_over(wall_candidates(spheres, walls, skin), lists.walls, wall_type,
                           [](Candidate a, Candidate b) {
                             return a.second < b.second || (a.second == b.second && a.first < b.first);
                           });
  lists.spheres.balance = sphere_balance;
  lists.walls.balance = wall_balance;
  index_lists(lists, spheres.size());
  lists.reference.sphere_position = spheres.position;
  lists.reference.group_displacement.resize(groups.size());
  lists.reference.group_orientation.resize(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    lists.reference.group_displacement[g] = groups[g].displacement;
    lists.reference.group_orientation[g] = groups[g].orientation;
  }
  ++lists.builds;
}

}  // namespace ballast::dem
