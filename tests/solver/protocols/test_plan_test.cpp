// Test plans from config/paper.json (the paper's Fig. 3 and Sect. 2.2 with this reproduction's
// assumptions), the protocol keys' validation, and the lower frame's velocity ramp. Expected numbers
// are worked by hand from the configuration.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ballast/dem/control/ramped_velocity.h"
#include "ballast/dem/protocols/test_plan.h"

namespace ballast::dem {
namespace {

nlohmann::json paper_json() {
  std::ifstream in(std::string(BALLAST_SOURCE_DIR) + "/config/paper.json");
  return nlohmann::json::parse(in);
}

void expect_config_error(const nlohmann::json& doc, const std::string& fragment) {
  try {
    parse_study(doc, "test.json");
    ADD_FAILURE() << "no error for " << fragment;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(TestPlan, CompressionFollowsFigure3) {
  const Study study = parse_study(paper_json(), "paper.json", "full");
  const TestPlan plan = compression_plan(study);
  const auto& seg = plan.plate.segments();
  // 4 cycles x (5 levels x (ramp + hold) + unload ramp + hold).
  ASSERT_EQ(seg.size(), 48u);
  const double scale = 1000;  // simulation.loading_rate_scale
  EXPECT_DOUBLE_EQ(seg[0].level, 10e3);
  EXPECT_DOUBLE_EQ(seg[0].rate, 400 * scale);
  EXPECT_DOUBLE_EQ(seg[1].duration, 120 / scale);   // first cycle: every level 2 min
  EXPECT_DOUBLE_EQ(seg[13].duration, 60 / scale);   // second cycle, 10 kN: 1 min
  EXPECT_DOUBLE_EQ(seg[21].duration, 120 / scale);  // second cycle, 30 kN: 2 min
  EXPECT_DOUBLE_EQ(seg[10].level, 1e3);             // unload_level between cycles
  EXPECT_DOUBLE_EQ(seg[10].rate, 1000 * scale);
  EXPECT_DOUBLE_EQ(seg[11].duration, 60 / scale);   // unload_hold
  EXPECT_DOUBLE_EQ(seg[46].level, 0.0);             // complete unloading at the end
  // Experiment time: ramps up 30/0.4 + 3 x 29/0.4 s, down 3 x 29 + 30 s, holds 5 x 120 +
  // 3 x (4 x 60 + 120) + 4 x 60 s: 2329.5 s.
  EXPECT_NEAR(plan.plate.remaining_time(), 2329.5 / scale, 1e-12);
  EXPECT_DOUBLE_EQ(plan.sample_interval, 2 / scale);  // the experiment's 0.5 Hz
  EXPECT_FALSE(plan.shear);
}

TEST(TestPlan, ShearLoadsConsolidatesAndShearsAtTheScaledSpeed) {
  const Study study = parse_study(paper_json(), "paper.json", "full");
  const TestPlan plan = shear_plan(study, 20e3);
  ASSERT_EQ(plan.plate.segments().size(), 2u);
  EXPECT_DOUBLE_EQ(plan.plate.segments()[0].level, 20e3);
  EXPECT_DOUBLE_EQ(plan.plate.segments()[1].duration, 60.0 / 1000);
  ASSERT_TRUE(plan.shear);
  EXPECT_NEAR(plan.shear->speed, 1e-3 / 60 * 1000, 1e-15);       // 1 mm/min x 1000
  EXPECT_NEAR(plan.shear->ramp, 2 * 0.5e-3 / plan.shear->speed, 1e-15);  // 0.5 mm of ramp
  EXPECT_DOUBLE_EQ(plan.shear->path, 30e-3);
  EXPECT_THROW(shear_plan(study, 0.0), std::invalid_argument);
  EXPECT_NE(plan.to_json(), shear_plan(study, 10e3).to_json());
}

TEST(TestPlan, ProtocolKeysAreValidated) {
  nlohmann::json doc = paper_json();
  doc["simulation"]["servo"]["gain"] = 1.5;
  expect_config_error(doc, "/simulation/servo/gain");
  doc = paper_json();
  doc["simulation"]["servo"]["integral_gain"] = 0.6;
  expect_config_error(doc, "/simulation/servo/integral_gain");
  doc = paper_json();
  doc["compression"]["loading_rate"] = "400 mm/s";
  expect_config_error(doc, "is not a force_rate unit");
  doc = paper_json();
  doc["simulation"]["shear_ramp"] = "40 mm";
  expect_config_error(doc, "/simulation/shear_ramp");
  doc = paper_json();
  doc["simulation"]["servo"].erase("max_inertial_number");
  expect_config_error(doc, "/simulation/servo/max_inertial_number: missing");
}

TEST(VelocityRamp, CoversThePathAndStops) {
  const VelocityRamp r = VelocityRamp::covering(Vec3::UnitX(), 10e-3, 0.02, 1.0, 0.1);
  EXPECT_DOUBLE_EQ(r.velocity(0.99).x(), 0.0);
  EXPECT_NEAR(r.velocity(1.05).x(), 0.01, 1e-15);  // halfway up the ramp
  EXPECT_DOUBLE_EQ(r.velocity(1.2).x(), 0.02);
  EXPECT_DOUBLE_EQ(r.stop, 1.0 + 0.05 + 0.5);    // ramp covers half of 0.1 s at full speed
  EXPECT_DOUBLE_EQ(r.velocity(r.stop).x(), 0.0);
  double path = 0;
  const double dt = 1e-5;
  for (double t = 0; t < 2.0; t += dt) path += r.velocity(t).x() * dt;
  EXPECT_NEAR(path, 10e-3, 3 * 0.02 * dt);  // a left Riemann sum: off by under a step at each kink
  EXPECT_THROW(VelocityRamp::covering(Vec3::UnitX(), 1e-3, 0.02, 0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ballast::dem
