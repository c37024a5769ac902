// Results must not depend on the thread count, and neighbour-list rebuilds must not change the
// physics (the contact history survives them).
#include <omp.h>

#include "ballast/dem/parallel.h"

#include <gtest/gtest.h>

#include "scenes.h"

namespace ballast::dem {
namespace {

// Runs the scene and returns the number of sphere contacts seen, summed over every 100th step.
std::size_t run_counting(Simulation& sim, int steps) {
  std::size_t seen = 0;
  for (int k = 0; k < steps; k += 100) {
    sim.run(100);
    seen += sim.contact_statistics().sphere_contacts;
  }
  return seen;
}

void expect_identical(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.clumps().size(), b.clumps().size());
  for (std::size_t c = 0; c < a.clumps().size(); ++c) {
    ASSERT_EQ(a.clumps().position[c], b.clumps().position[c]) << "clump " << c;
    ASSERT_EQ(a.clumps().velocity[c], b.clumps().velocity[c]) << "clump " << c;
    ASSERT_EQ(a.clumps().orientation[c].coeffs(), b.clumps().orientation[c].coeffs()) << "clump " << c;
    ASSERT_EQ(a.clumps().angular_momentum[c], b.clumps().angular_momentum[c]) << "clump " << c;
  }
  for (std::size_t g = 0; g < a.wall_groups().size(); ++g)
    ASSERT_EQ(a.wall_groups()[g].force, b.wall_groups()[g].force) << "group " << g;
}

TEST(SolverDeterminism, OneAndTwoThreadsGiveTheSameBits) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  // 6 x 6 x 8 clumps: 864 spheres and ~2500 listed pairs, enough for the loops to run in parallel.
  Simulation one = testing::shaken_box(6, 8, 5e-4);
  run_counting(one, 4000);
  omp_set_num_threads(2);
  Simulation two = testing::shaken_box(6, 8, 5e-4);
  const std::size_t seen = run_counting(two, 4000);
  Simulation again = testing::shaken_box(6, 8, 5e-4);
  run_counting(again, 4000);
  omp_set_num_threads(saved);
  EXPECT_GT(two.sphere_pairs().size(), static_cast<std::size_t>(min_parallel_pairs));
  EXPECT_GT(seen, 500u);  // the run had real collisions
  expect_identical(one, two);
  expect_identical(two, again);
}

TEST(SolverDeterminism, ListRebuildsDoNotChangeTheRun) {
  // A skin of 20 um forces a rebuild every few steps, one of 3 mm almost never: history carried
  // over at every rebuild gives the same bits.
  Simulation often = testing::shaken_box(4, 4, 2e-5);
  const std::size_t seen = run_counting(often, 4000);
  Simulation rarely = testing::shaken_box(4, 4, 3e-3);
  run_counting(rarely, 4000);
  EXPECT_GT(often.list_builds(), 10 * rarely.list_builds());
  EXPECT_GT(seen, 200u);
  expect_identical(often, rarely);
}

}  // namespace
}  // namespace ballast::dem
