// Results must not depend on the thread count, and neighbour-list rebuilds must not change the
// physics (the contact history survives them).
#include <omp.h>

#include "ballast/dem/parallel.h"

#include <gtest/gtest.h>

#include "scenes.h"

namespace ballast::dem {
namespace {

// Runs the scene and returns the number of sphere contacts seen, summed over every 10th step.
std::size_t run_counting(Simulation& sim, int steps) {
  std::size_t seen = 0;
  for (int k = 0; k < steps; k += 10) {
    sim.run(10);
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
  // Every loop runs in parallel however small (the thresholds only save overhead).
  const ParallelThresholds saved_thresholds = parallel_thresholds();
  parallel_thresholds() = ParallelThresholds{0, 0};
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  Simulation one = testing::shaking_pile(1e-3);
  run_counting(one, 2000);
  omp_set_num_threads(2);
  Simulation two = testing::shaking_pile(1e-3);
  const std::size_t seen = run_counting(two, 2000);
  Simulation again = testing::shaking_pile(1e-3);
  run_counting(again, 2000);
  omp_set_num_threads(saved);
  parallel_thresholds() = saved_thresholds;
  EXPECT_GT(seen, 20000u);  // ~150 contacts in each of 200 samples
  expect_identical(one, two);
  expect_identical(two, again);
}

// A run inside another parallel region (the diagnosis runs several engines at once) gets teams of
// one thread however many it asks for; the neighbour search once split its spheres by the count it
// asked for, so half of them went unlisted and a quick-profile specimen collapsed under the plate.
TEST(SolverDeterminism, ARunInsideAnotherParallelRegionGivesTheSameBits) {
  const ParallelThresholds saved_thresholds = parallel_thresholds();
  parallel_thresholds() = ParallelThresholds{0, 0};
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  Simulation alone = testing::shaking_pile(1e-3);
  run_counting(alone, 500);
  Simulation nested = testing::shaking_pile(1e-3);
#pragma omp parallel num_threads(2)
#pragma omp single
  run_counting(nested, 500);
  omp_set_num_threads(saved);
  parallel_thresholds() = saved_thresholds;
  expect_identical(alone, nested);
}

TEST(SolverDeterminism, ListRebuildsDoNotChangeTheRun) {
  // A skin of 2 um forces frequent rebuilds, one of 3 mm almost none: history carried
  // over at every rebuild gives the same bits.
  Simulation often = testing::shaking_pile(2e-6);
  const std::uint64_t before = often.list_builds();
  const std::size_t seen = run_counting(often, 4000);
  Simulation rarely = testing::shaking_pile(3e-3);
  run_counting(rarely, 4000);
  EXPECT_GT(often.list_builds() - before, 1000u);
  EXPECT_LT(rarely.list_builds() - before, 100u);
  EXPECT_GT(seen, 40000u);  // ~150 contacts in each of 400 samples
  expect_identical(often, rarely);
}

}  // namespace
}  // namespace ballast::dem
