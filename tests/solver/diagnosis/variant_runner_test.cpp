// The diagnosis's forward runs: a batch simulated in parallel (VariantRunner::run_all, one engine
// per thread) must give, sample for sample, what one run at a time gives. Engines share a process
// there, so any state they share would show here. (An earlier run_all ran the batch in an OpenMP
// loop; in it the neighbour search listed half the spheres, and a quick-profile Hertz-Mindlin
// compression showed an initial path of 44 mm instead of 1 mm. That bug is covered where it was,
// by SolverDeterminism; this tiny box lies below the engine's parallel thresholds.) On the tiny box
// of analysis/diagnosis/tiny-profile.json.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "tiny_study.h"

namespace ballast::analysis::diagnosis {
namespace {

TEST(DiagnosisVariantRunner, ABatchInParallelEqualsOneRunAtATime) {
  const Study study = tiny_study();
  const dem::ModelVariant v = model_variant(study, "calcite_cdm");
  const std::vector<TestRequest> requests = {{TestKind::compression, 0, 1}, {TestKind::compression, 0, 2},
                                             {TestKind::shear, study.shear.normal_loads.front(), 1}};
  VariantRunner batch_runner(study, "calcite_cdm", "");
  const std::vector<Recording> batch = batch_runner.run_all(v, requests);
  ASSERT_EQ(batch.size(), requests.size());
  EXPECT_EQ(batch_runner.simulations(), 3);
  for (std::size_t k = 0; k < requests.size(); ++k) {
    VariantRunner alone(study, "calcite_cdm", "");
    const Recording r = alone.run(v, requests[k]);
    for (const char* c : {channel::normal_force, channel::vertical_path}) {
      ASSERT_EQ(r.values(c).size(), batch[k].values(c).size()) << k << " " << c;
      EXPECT_EQ(r.values(c), batch[k].values(c)) << k << " " << c;
    }
  }
}

// The rig records the plate's tilt as the laboratory's four sensors give it: exactly level without
// a tilt seat, turned with one: at 1e-3 rad/(N m) the plate on seed 1's specimen turned by up to
// 0.011 rad (measured); 1e-4 rad, four times the concealed rig's sensor noise in the angle, is the
// floor asserted.
TEST(DiagnosisVariantRunner, ThePlateTiltIsRecordedAndZeroWithoutASeat) {
  const Study study = tiny_study();
  dem::ModelVariant level = model_variant(study, "calcite_cdm"), seated = level;
  seated.plate_tilt_compliance = 1e-3;
  VariantRunner runner(study, "calcite_cdm", "");
  const TestRequest compression{TestKind::compression, 0, 1};
  const std::vector<double> flat = runner.run(level, compression).values(channel::plate_tilt);
  ASSERT_FALSE(flat.empty());
  EXPECT_EQ(*std::max_element(flat.begin(), flat.end()), 0.0);
  const std::vector<double> turned = runner.run(seated, compression).values(channel::plate_tilt);
  EXPECT_GT(*std::max_element(turned.begin(), turned.end()), 1e-4);
}

// Every test is built on a specimen of its own, as in the laboratory: compression on the repeat's
// seed, each shear load on another; the same request always on the same one.
TEST(DiagnosisVariantRunner, EveryTestOfARepeatHasItsOwnSpecimen) {
  const TestRequest compression{TestKind::compression, 0, 7}, shear_10{TestKind::shear, 10e3, 7},
      shear_20{TestKind::shear, 20e3, 7}, shear_10_next{TestKind::shear, 10e3, 8};
  EXPECT_EQ(specimen_seed(compression), 7u);
  const std::set<std::uint64_t> seeds = {specimen_seed(compression), specimen_seed(shear_10), specimen_seed(shear_20),
                                         specimen_seed(shear_10_next)};
  EXPECT_EQ(seeds.size(), 4u);
  EXPECT_EQ(specimen_seed(shear_10), specimen_seed(TestRequest{TestKind::shear, 10e3, 7}));
  EXPECT_NE(specimen_seed(shear_10), specimen_seed(TestRequest{TestKind::shear, 10e3 + 1, 7}));
}

// The concealed generator's operator misses the nominal load (TestRequest::load_factor): the test
// holds the missed load, on the specimen of the nominal one, so a plant and its unplanted twin
// run on the same specimens. The servo holds the plate at its target (the rig's own tests), so the
// median normal force while shearing follows the factor to within a percent.
TEST(DiagnosisVariantRunner, AMissedLoadActsOnTheTestNotOnTheSpecimen) {
  const Study study = tiny_study();
  const dem::ModelVariant v = model_variant(study, "calcite_cdm");
  VariantRunner runner(study, "calcite_cdm", "");
  TestRequest nominal{TestKind::shear, study.shear.normal_loads.front(), 1}, missed = nominal;
  missed.load_factor = 1.05;
  const Recording a = runner.run(v, nominal), b = runner.run(v, missed);
  EXPECT_EQ(a.meta.seed, b.meta.seed);
  EXPECT_EQ(a.meta.normal_load, b.meta.normal_load) << "the recording names the nominal load";
  const auto median_force = [](const Recording& r) {
    std::vector<double> f = r.values(channel::normal_force);
    f.erase(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(f.size() / 2));  // while shearing
    std::nth_element(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(f.size() / 2), f.end());
    return f[f.size() / 2];
  };
  EXPECT_NEAR(median_force(b) / median_force(a), 1.05, 0.01);
}

}  // namespace
}  // namespace ballast::analysis::diagnosis
