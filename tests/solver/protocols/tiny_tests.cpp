// Whole tests on the tiny specimen (tiny_rig.h): the servo's tolerances of issue 8 (within 1 % of
// the level in holds, within 2 % of the normal load while shearing), no sphere leaving the box, and
// the recorded channels with the results schema's names and units (common/include/ballast/recording.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "ballast/dem/control/force_servo.h"
#include "ballast/dem/protocols/inertial_number.h"
#include "ballast/dem/protocols/test_run.h"
#include "scenes.h"

namespace ballast::dem {
namespace {

const ForceServo& servo_of(const Simulation& sim, const Rig& rig) {
  return dynamic_cast<const ForceServo&>(*sim.wall_group(rig.plate).driver);
}

void expect_schema(const Recording& rec, std::set<std::string> names) {
  for (const Channel& c : rec.channels()) {
    EXPECT_TRUE(names.erase(c.name)) << "unexpected channel " << c.name;
    EXPECT_FALSE(c.unit.empty()) << c.name;
    EXPECT_EQ(c.unit, expected_unit(c.name)) << c.name;
    for (double v : c.values) ASSERT_TRUE(std::isfinite(v)) << c.name;
  }
  EXPECT_TRUE(names.empty()) << "missing channel " << (names.empty() ? "" : *names.begin());
  const auto& t = rec.values(channel::time);
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
  for (double p : rec.values(channel::porosity)) ASSERT_TRUE(p > 0 && p < 1) << p;
  for (double y : rec.values(channel::yielding_ratio)) ASSERT_TRUE(y >= 0 && y <= 1) << y;
  for (double i : rec.values(channel::inertial_number)) ASSERT_GE(i, 0.0);
  write_hdf5(rec, "tiny_channels.h5");
  EXPECT_EQ(read_hdf5("tiny_channels.h5"), rec);
}

TEST(TinyCompression, HoldsEveryLevelKeepsTheSpheresInAndRecordsTheSchema) {
  const Study study = scenes::study(scenes::Scale::tiny);
  std::size_t hold_samples = 0, escapes = 0, segment = 0;
  double worst = 0, worst_at_start = 0;
  RunControl control;
  control.on_sample = [&](const Simulation& sim, const Rig& rig) {
    escapes += worst_escape(sim, rig).distance > 0;
    const LoadProgramme& p = servo_of(sim, rig).programme();
    if (p.ramping() || p.finished() || p.target() == 0) return;
    const double deviation = std::abs(sim.wall_group(rig.plate).force.z() - p.target()) / p.target();
    // The first sample of a hold may fall in the transient the ramp left (the plate was moving at the
    // ramp's speed); the hold is judged after it, one sample interval (2 s of the experiment) in.
    if (p.segment() != segment) {
      segment = p.segment();
      worst_at_start = std::max(worst_at_start, deviation);
      return;
    }
    ++hold_samples;
    worst = std::max(worst, deviation);
  };
  const TestResult r = run_test(scenes::rig(study, scenes::Scale::tiny, study.material("calcite"), "cdm"), compression_plan(study), control);
  RecordProperty("worst_hold_deviation", std::to_string(worst));
  RecordProperty("worst_hold_start_deviation", std::to_string(worst_at_start));
  // 12 holds of 10-20 s of experiment time, samples every 2 s, less each hold's first: about 90.
  EXPECT_GT(hold_samples, 70u);
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(escapes, 0u);
  expect_schema(r.recording, {channel::time, channel::normal_force, channel::vertical_path, channel::plate_tilt, channel::yielding_ratio,
                              channel::sliding_ratio, channel::mean_contact_force, channel::porosity,
                              channel::inertial_number});
  const auto& f = r.recording.values(channel::normal_force);
  EXPECT_NEAR(*std::max_element(f.begin(), f.end()), 1.2e3, 0.01 * 1.2e3);  // the top level
  EXPECT_NEAR(f.back(), 0.0, 0.01 * 1.2e3);                                // unloaded completely
  EXPECT_GT(r.recording.values(channel::vertical_path).back(), 0.0);        // it settled
}

TEST(TinyShear, HoldsTheNormalLoadWhileShearingKeepsTheSpheresInAndRecordsTheSchema) {
  const Study study = scenes::study(scenes::Scale::tiny);
  std::size_t escapes = 0;
  RunControl control;
  control.on_sample = [&](const Simulation& sim, const Rig& rig) { escapes += worst_escape(sim, rig).distance > 0; };
  const double load = 0.8e3;
  const TestResult r = run_test(scenes::rig(study, scenes::Scale::tiny, study.material("calcite"), "cdm"), shear_plan(study, load), control);
  const Recording& rec = r.recording;
  // Some forty clumps shear in avalanches (scenes::shear_servo).
  const scenes::ServoCheck servo = scenes::shear_servo(rec, load, study.simulation.servo.max_inertial_number);
  RecordProperty("worst_shear_deviation", std::to_string(servo.worst));
  RecordProperty("avalanche_samples", std::to_string(servo.avalanche_samples));
  EXPECT_LT(servo.worst, 0.02);
  EXPECT_LT(servo.avalanche_samples, rec.length() / 10);  // 8 of 167 samples when written
  EXPECT_EQ(escapes, 0u);
  expect_schema(rec, {channel::time, channel::normal_force, channel::vertical_path, channel::shear_path,
                      channel::shear_force, channel::plate_tilt, channel::yielding_ratio, channel::sliding_ratio,
                      channel::mean_contact_force, channel::porosity, channel::inertial_number});
  const auto& s = rec.values(channel::shear_path);
  EXPECT_DOUBLE_EQ(s.front(), 0.0);
  // The lower frame stops after 5 mm (tiny profile's path), within one step at full speed.
  EXPECT_NEAR(s.back(), 5e-3, 1e-3 / 60 * 1000 * r.final_state.time_step() * 1.01);
  EXPECT_DOUBLE_EQ(rec.values(channel::vertical_path).front(), 0.0);  // zero at the start of shearing
  // The specimen resists being sheared: the median shear force over the second half of the path is
  // above 0.2 x the normal load, a friction angle of 11 deg, far below what clumps of mu = 0.45 mobilise
  // (the paper's Table 4: 53-65 deg).
  std::vector<double> resisting;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k] >= 2.5e-3) resisting.push_back(rec.values(channel::shear_force)[k]);
  ASSERT_FALSE(resisting.empty());
  std::nth_element(resisting.begin(), resisting.begin() + resisting.size() / 2, resisting.end());
  EXPECT_GT(resisting[resisting.size() / 2], 0.2 * load);
}

// The recorded inertial number is the peak over windows of a tenth of the sample interval
// (recorder.h), so it is at least the one from the interval's mean speed, which hides a collapse
// shorter than the interval. Both are computed here at the sample's pressure and height from the
// recorded channels; the recorded one uses each window's own, which moves little in a 2 s interval
// of experiment time (hence 0.9). Measured when written: the peak up to 2.01 times the mean (with
// the peak taken over the whole interval, as before, the ratio is 1); no sample above the cap.
TEST(TinyShear, RecordsThePeakInertialNumberOfTheSampleInterval) {
  const Study study = scenes::study(scenes::Scale::tiny);
  RiggedTest test = scenes::rig(study, scenes::Scale::tiny, study.material("calcite"), "cdm");
  const Rig rig = test.rig;
  const double load = 0.8e3;
  const Recording rec = run_test(std::move(test), shear_plan(study, load), {}).recording;
  const auto& t = rec.values(channel::time);
  const auto& down = rec.values(channel::vertical_path);
  const auto& along = rec.values(channel::shear_path);
  const auto& force = rec.values(channel::normal_force);
  const auto& porosity = rec.values(channel::porosity);
  const auto& recorded = rec.values(channel::inertial_number);
  double largest_ratio = 0;
  std::size_t mean_above_cap = 0, peak_above_cap = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double speed = std::hypot(down[k] - down[k - 1], along[k] - along[k - 1]) / (t[k] - t[k - 1]);
    const double height = rig.solid_volume / (rig.plate_area() * (1 - porosity[k]));
    const double mean = inertial_number(speed, height, rig.particle_size, force[k] / rig.plate_area(), rig.particle_density);
    ASSERT_GE(recorded[k], 0.9 * mean) << "sample " << k;
    if (mean > 0) largest_ratio = std::max(largest_ratio, recorded[k] / mean);
    mean_above_cap += mean > study.simulation.servo.max_inertial_number;
    peak_above_cap += recorded[k] > study.simulation.servo.max_inertial_number;
  }
  RecordProperty("largest_peak_over_mean", std::to_string(largest_ratio));
  RecordProperty("samples_mean_above_cap", std::to_string(mean_above_cap));
  RecordProperty("samples_peak_above_cap", std::to_string(peak_above_cap));
  EXPECT_GT(largest_ratio, 1.5);
  EXPECT_GE(peak_above_cap, mean_above_cap);
}

}  // namespace
}  // namespace ballast::dem
