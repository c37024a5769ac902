#include "ballast/dem/geometry/clump_count.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "ballast/dem/geometry/clump_template.h"
#include "paper_clump.h"

namespace ballast::dem {
namespace {

// Paper, Sect. 2 and 3.3: 26 kg of ballast at 2822.2 (Calcite) or 2660.0 (Kieselkalk) kg/m3 in clumps
// of 2.77764e-6 m3 gives 26 / 7.83905e-3 = 3316.7 and 26 / 7.38851e-3 = 3519.0 clumps
// ("between 3300 and 3500" in the paper).
TEST(GeometryClumpCount, PaperSpecimenOf26Kilograms) {
  const double volume = build_clump_template(testing::paper_clump()).volume;
  EXPECT_EQ(clump_count(26.0, 2822.2, volume), 3317);
  EXPECT_EQ(clump_count(26.0, 2660.0, volume), 3519);
}

TEST(GeometryClumpCount, RoundsToTheNearestCount) {
  EXPECT_EQ(clump_count(2.49, 1.0, 1.0), 2);
  EXPECT_EQ(clump_count(2.51, 1.0, 1.0), 3);
}

TEST(GeometryClumpCount, RejectsNonPositiveInputsAndLessThanHalfAClump) {
  EXPECT_THROW(clump_count(0.0, 2822.2, 1e-6), std::invalid_argument);
  EXPECT_THROW(clump_count(26.0, -1.0, 1e-6), std::invalid_argument);
  EXPECT_THROW(clump_count(26.0, 2822.2, 0.0), std::invalid_argument);
  EXPECT_THROW(clump_count(0.4, 1.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::dem
