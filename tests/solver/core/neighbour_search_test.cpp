// The neighbour lists against brute force.
#include <algorithm>
#include <cstdint>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "ballast/dem/contact/force_loop.h"
#include "ballast/dem/contact/neighbour_search.h"
#include "scenes.h"

namespace ballast::dem {
namespace {

TEST(SolverNeighbourSearch, ListsExactlyThePairsWithinTheSkin) {
  Simulation sim = testing::shaking_pile(1.5e-3);
  sim.run(100);
  const Spheres& s = sim.spheres();
  const double skin = 3e-3;
  NeighbourLists lists;
  const PairTypeFn no_type = [](std::uint32_t, std::uint32_t) { return 0u; };
  rebuild_lists(s, {}, {}, skin, no_type, no_type, lists);
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected, listed;
  for (std::uint32_t i = 0; i < s.size(); ++i)
    for (std::uint32_t j = i + 1; j < s.size(); ++j) {
      const double reach = s.radius[i] + s.radius[j] + skin;
      if (s.clump[i] != s.clump[j] && (s.position[i] - s.position[j]).squaredNorm() < reach * reach)
        expected.insert({i, j});
    }
  const PairList& pl = lists.spheres;
  for (std::size_t p = 0; p < pl.size(); ++p) {
    listed.insert({pl.first[p], pl.second[p]});
    if (p > 0) {  // sorted by (first, second): the order every sum over pairs follows
      EXPECT_TRUE(pl.first[p - 1] < pl.first[p] || (pl.first[p - 1] == pl.first[p] && pl.second[p - 1] < pl.second[p]));
    }
  }
  EXPECT_GT(expected.size(), 300u);
  EXPECT_EQ(listed, expected);
  // The incidence lists every pair once under each of its spheres.
  std::size_t as_first = 0, as_second = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    as_first += lists.incidence.first_begin[k + 1] - lists.incidence.first_begin[k];
    for (std::uint32_t q = lists.incidence.second_begin[k]; q < lists.incidence.second_begin[k + 1]; ++q)
      EXPECT_EQ(pl.second[lists.incidence.second_pairs[q]], k);
    as_second += lists.incidence.second_begin[k + 1] - lists.incidence.second_begin[k];
  }
  EXPECT_EQ(as_first, pl.size());
  EXPECT_EQ(as_second, pl.size());
}

// The lists stay complete while the two largest clump displacements since the build add up to at
// most the skin (TwoLargest): a sphere flying at 10 m/s (10 um a step) at one at rest crosses the
// 1 mm skin in 100 steps, so about 89 builds over its first 8900 steps, not the 178 that rebuilding
// at twice the largest displacement gives; and it still meets the other sphere, at about step 9000.
TEST(SolverNeighbourSearch, OneMovingClumpRebuildsTheListsOncePerSkinOfTravel) {
  Simulation sim("hertz_mindlin");
  const auto m = sim.add_material(testing::calcite());
  const double r = 5e-3;
  sim.add_sphere(Vec3(0, 0, 0), r, m);
  sim.add_sphere(Vec3(2 * r + 0.09, 0, 0), r, m, {.velocity = Vec3(-10, 0, 0)});
  sim.set_skin(1e-3);
  sim.set_time_step(1e-6);
  sim.run(8900);
  EXPECT_GE(sim.list_builds(), 87u);
  EXPECT_LE(sim.list_builds(), 91u);
  double most = 0;
  for (int k = 0; k < 300; ++k) {
    sim.step();
    if (sim.sphere_pairs().size() == 1) most = std::max(most, sim.sphere_pairs().normal_force[0]);
  }
  EXPECT_GT(most, 100.0);  // N: a 10 m/s Hertz impact of 5 mm calcite spheres peaks in the kN
}

// A shaking pile, looked at every `steps` steps, `samples` times; returns the number of list builds.
template <class Look>
std::uint64_t watch_shaking_pile(int samples, int steps, Look look) {
  Simulation sim = testing::shaking_pile(2e-5);
  for (int k = 0; k < samples; ++k) {
    sim.run(static_cast<std::uint64_t>(steps));
    look(sim);
  }
  return sim.list_builds();
}

TEST(SolverNeighbourSearch, EveryTouchingPairIsListedBetweenRebuilds) {
  std::size_t touching_seen = 0;
  const std::uint64_t builds = watch_shaking_pile(100, 10, [&](const Simulation& sim) {
    const Spheres& s = sim.spheres();
    std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
    for (std::size_t p = 0; p < sim.sphere_pairs().size(); ++p)
      listed.insert({sim.sphere_pairs().first[p], sim.sphere_pairs().second[p]});
    for (std::uint32_t i = 0; i < s.size(); ++i)
      for (std::uint32_t j = i + 1; j < s.size(); ++j)
        if (s.clump[i] != s.clump[j] && (s.position[i] - s.position[j]).norm() < s.radius[i] + s.radius[j]) {
          ++touching_seen;
          ASSERT_EQ(listed.count({i, j}), 1u) << "touching pair " << i << " " << j << " not listed";
        }
  });
  EXPECT_GT(touching_seen, 5000u);  // ~100 touching sphere pairs in each of 100 samples
  EXPECT_GT(builds, 5u);
}

// The gather adds every listed pair's slot in the order by second sphere, touching or not, so the
// slots must be that order (each pair once, second spheres ascending) and a pair that does not touch
// must hold zero there, across rebuilds and contact ends; the list-order slots stay zero.
TEST(SolverNeighbourSearch, TheBySecondSlotsAreInOrderAndZeroWhereNoPairTouches) {
  std::size_t touching_seen = 0, apart_seen = 0;
  const std::uint64_t builds = watch_shaking_pile(50, 20, [&](const Simulation& sim) {
    const PairList& pl = sim.sphere_pairs();
    ASSERT_EQ(pl.second_slot.size(), pl.size());
    std::vector<std::int64_t> second_at(pl.size(), -1);
    for (std::size_t p = 0; p < pl.size(); ++p) {
      const std::uint32_t q = pl.second_slot[p];
      ASSERT_LT(q, pl.size());
      ASSERT_EQ(second_at[q], -1) << "slot " << q << " taken twice";
      second_at[q] = pl.second[p];
      ASSERT_EQ(pl.force[p], Vec3::Zero()) << "pair " << p;
      ASSERT_EQ(pl.torque_second[p], Vec3::Zero()) << "pair " << p;
      if (pl.touching[p]) {
        ++touching_seen;
      } else {
        ++apart_seen;
        ASSERT_EQ(pl.force_by_second[q], Vec3::Zero()) << "pair " << p;
        ASSERT_EQ(pl.torque_by_second[q], Vec3::Zero()) << "pair " << p;
      }
    }
    ASSERT_TRUE(std::is_sorted(second_at.begin(), second_at.end()));
  });
  EXPECT_GT(touching_seen, 2000u);
  EXPECT_GT(apart_seen, 2000u);
  EXPECT_GT(builds, 3u);
}

// The gather reads one row sum per sphere instead of the pairs whose first it is; the contact pass
// evaluates only the pairs that touch, so the sum of a row whose contacts all ended must still be
// written (zero), in list order, bit for bit what summing the row's pair forces gives.
TEST(SolverNeighbourSearch, EachRowSumIsItsPairsForcesSummedInListOrder) {
  std::size_t rows_checked = 0, empty_rows_after_contact = 0;
  std::vector<std::uint8_t> touched_before;
  watch_shaking_pile(50, 20, [&](const Simulation& sim) {
    const PairList& pl = sim.sphere_pairs();
    for (std::size_t p = 0; p < pl.size();) {
      const std::uint32_t i = pl.first[p];
      Vec3 sum = Vec3::Zero();
      bool any = false;
      for (; p < pl.size() && pl.first[p] == i; ++p) {
        if (pl.touching[p]) sum += pl.force_at(p);
        any = any || pl.touching[p];
      }
      ASSERT_EQ(pl.row_force[i], sum) << "row of sphere " << i;
      ++rows_checked;
      if (!any && i < touched_before.size() && touched_before[i]) ++empty_rows_after_contact;
    }
    touched_before.assign(sim.spheres().size(), 0);
    for (std::size_t p = 0; p < pl.size(); ++p) touched_before[pl.first[p]] |= pl.touching[p];
  });
  EXPECT_GT(rows_checked, 5000u);
  EXPECT_GT(empty_rows_after_contact, 10u);  // rows that lost their last contact were among them
}

// Rows of 4, 4 and 2 pairs (first = 0, 1, 2); only row 0 touches. At equal counts two threads would
// split at pair 5, inside row 1, moved to its end (8): 8 of 10 pairs and all the contacts on thread 0.
// At equal cost (row 0: 4 x 6, rows 1-2: 6 x 1; total 30, half 15) thread 1 starts at row 1 (pair 4).
TEST(SolverNeighbourSearch, ThreadsSplitTheContactPassAtEqualCostOnRowBoundaries) {
  PairList pl;
  pl.resize(10);
  const std::uint32_t first[10] = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2};
  for (std::size_t p = 0; p < 10; ++p) {
    pl.first[p] = first[p];
    pl.second[p] = static_cast<std::uint32_t>(3 + p);
    if (p < 4) pl.state[p].normal = Vec3::UnitZ();
  }
  EXPECT_EQ(detail::thread_start(pl, 1, 2), 8u);  // no cost yet: equal counts
  mark_contacts(pl);
  ASSERT_EQ(pl.cost.size(), 11u);
  EXPECT_EQ(pl.cost.back(), 30u);
  EXPECT_EQ(detail::thread_start(pl, 0, 2), 0u);
  EXPECT_EQ(detail::thread_start(pl, 1, 2), 4u);
  EXPECT_EQ(detail::thread_start(pl, 2, 2), 10u);
  EXPECT_EQ(detail::thread_start(pl, 1, 3), 4u);  // a third of 30 lies in row 0: rounded to its end
  parallel_thresholds().balance_by_cost = false;
  EXPECT_EQ(detail::thread_start(pl, 1, 2), 8u);
  parallel_thresholds().balance_by_cost = true;
}

}  // namespace
}  // namespace ballast::dem
