#include <gtest/gtest.h>

#include "ballast/config.h"
#include "ballast/dem/geometry/clump_template.h"
#include "paper_clump.h"

namespace ballast::dem {
namespace {

// The study's configuration must describe the paper's clump (Sect. 3.1), so that the template the
// simulations use is the one these tests prove.
TEST(GeometryTemplate, ConfiguredClumpIsThePapers) {
  const Study study = load_study(BALLAST_SOURCE_DIR "/config/paper.json");
  const std::vector<Sphere> expected = testing::paper_clump();
  ASSERT_EQ(study.clump.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(study.clump[i].radius, expected[i].radius, 1e-15);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(study.clump[i].centre[k], expected[i].centre[k], 1e-15);
  }
  EXPECT_NEAR(build_clump_template(study.clump).longest_axis, 25.6e-3, 1e-12);
}

}  // namespace
}  // namespace ballast::dem
