#include "ballast/dem/specimen/porosity.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ballast::dem {
namespace {

// The paper's specimen (Sect. 2, 3.3): 26 kg of Calcite at 2822.2 kg/m3 is 9.2127e-3 m3 of solid; at
// the target porosity 0.446 in the 300 x 300 mm box it stands 9.2127e-3 / (0.09 x 0.554) = 0.18477 m.
TEST(SpecimenPorosity, PaperSpecimenHeight) {
  const double solid = 26.0 / 2822.2;
  EXPECT_NEAR(height_at_porosity(solid, 0.3, 0.3, 0.446), 0.184771, 1e-6);
  EXPECT_NEAR(porosity(solid, 0.3, 0.3, 0.184771), 0.446, 1e-6);
}

TEST(SpecimenPorosity, DefinitionAndInverse) {
  EXPECT_DOUBLE_EQ(porosity(0.5, 1.0, 1.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(porosity(1.0, 2.0, 1.0, 1.0), 0.5);
  EXPECT_NEAR(porosity(0.3, 0.5, 0.4, height_at_porosity(0.3, 0.5, 0.4, 0.37)), 0.37, 1e-15);
}

TEST(SpecimenPorosity, RejectsImpossibleInputs) {
  EXPECT_THROW(porosity(1.0, 1.0, 1.0, 0.5), std::invalid_argument);  // more solid than bulk
  EXPECT_THROW(porosity(0.1, 0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(porosity(-0.1, 1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(height_at_porosity(0.1, 1.0, 1.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::dem
