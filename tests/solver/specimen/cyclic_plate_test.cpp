#include "ballast/dem/specimen/cyclic_plate.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ballast::dem {
namespace {

WallGroup plate_with(double upward_force, std::size_t contacts) {
  WallGroup g;
  g.force = Vec3(0, 0, upward_force);
  g.contacts = contacts;
  return g;
}

// Sect. 3.3: down at the set speed until the upper force, then up until the plate is free.
TEST(SpecimenCyclicPlate, PressesToTheUpperForceThenLiftsOff) {
  CyclicPlate plate(0.05, 3000);
  EXPECT_DOUBLE_EQ(plate.velocity(plate_with(0, 0), 0, 1e-6).z(), -0.05);   // approaching
  EXPECT_DOUBLE_EQ(plate.velocity(plate_with(2999, 12), 0, 1e-6).z(), -0.05);
  EXPECT_DOUBLE_EQ(plate.velocity(plate_with(3000, 12), 0, 1e-6).z(), 0.05);  // reversed at 3 kN
  EXPECT_DOUBLE_EQ(plate.velocity(plate_with(100, 3), 0, 1e-6).z(), 0.05);     // still touching
  EXPECT_EQ(plate.cycles(), 0);
  EXPECT_DOUBLE_EQ(plate.velocity(plate_with(0, 0), 0, 1e-6).z(), -0.05);     // free: cycle done
  EXPECT_EQ(plate.cycles(), 1);
  EXPECT_TRUE(plate.pressing());
}

TEST(SpecimenCyclicPlate, StateSurvivesSaveAndLoad) {
  CyclicPlate plate(0.05, 3000), copy(0.05, 3000);
  plate.velocity(plate_with(3500, 10), 0, 1e-6);
  copy.load(plate.save());
  EXPECT_FALSE(copy.pressing());
  EXPECT_DOUBLE_EQ(copy.velocity(plate_with(10, 1), 0, 1e-6).z(), 0.05);
}

TEST(SpecimenCyclicPlate, RejectsNonPositiveSettings) {
  EXPECT_THROW(CyclicPlate(0.0, 3000), std::invalid_argument);
  EXPECT_THROW(CyclicPlate(0.05, -1), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::dem
