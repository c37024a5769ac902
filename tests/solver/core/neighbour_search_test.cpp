// The neighbour lists against brute force.
#include <set>
#include <utility>

#include <gtest/gtest.h>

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

TEST(SolverNeighbourSearch, EveryTouchingPairIsListedBetweenRebuilds) {
  Simulation sim = testing::shaking_pile(2e-5);
  std::size_t touching_seen = 0;
  for (int k = 0; k < 100; ++k) {
    sim.run(10);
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
  }
  EXPECT_GT(touching_seen, 5000u);  // ~100 touching sphere pairs in each of 100 samples
  EXPECT_GT(sim.list_builds(), 5u);
}

}  // namespace
}  // namespace ballast::dem
