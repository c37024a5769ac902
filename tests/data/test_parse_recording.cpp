// Text file + manifest entry -> results-schema recording in SI units.
#include <gtest/gtest.h>

#include <cmath>

#include "ballast/data/error.h"
#include "ballast/data/parse_recording.h"

namespace ballast::data {
namespace {

namespace fs = std::filesystem;
const fs::path kFixtures = fs::path(BALLAST_SOURCE_DIR) / "tests" / "data" / "fixtures";

Manifest fixtures() { return load_manifest(kFixtures / "manifest.json"); }

TEST(DataParseRecording, FourDialectsGiveTheSameRecording) {
  // The four fixture files spell one test (fixtures/manifest.json): 0..6 s, 0.012..1234.5 kN, sensors in mm
  // or um. Sensor readings at t = 2 s: 0.101, 0.103, 0.099, 0.097 mm -> mean 0.1 mm.
  const Manifest m = fixtures();
  std::vector<Recording> recs;
  for (const auto& f : m.files) recs.push_back(parse_recording(f, m));
  for (const Recording& r : recs) {
    SCOPED_TRACE(r.meta.parameters.dump());
    ASSERT_EQ(r.length(), 4u);
    EXPECT_EQ(r.meta.source, Source::experiment);
    EXPECT_DOUBLE_EQ(r.values(channel::time)[3], 6.0);
    EXPECT_NEAR(r.values(channel::normal_force)[2], 10250.0, 1e-9);
    EXPECT_NEAR(r.values(channel::normal_force)[3], 1234500.0, 1e-6);
    EXPECT_NEAR(r.values(channel::vertical_path)[1], 0.1e-3, 1e-12);
    EXPECT_EQ(r.channel(channel::vertical_path).unit, "m");
    EXPECT_EQ(r.channel(channel::plate_tilt).unit, "rad");
  }
  EXPECT_EQ(recs[0].meta.parameters["encoding"], "latin-1");
  EXPECT_EQ(recs[0].meta.parameters["file_metadata"]["pruefung"], "Druckversuch Schotter");
  EXPECT_EQ(recs[1].meta.parameters["encoding"], "utf-8-bom");
}

TEST(DataParseRecording, TiltIsTheAngleOfThePlaneThroughTheSensors) {
  // Sensors at (+-0.13, +-0.13) m; readings 0.101, 0.103, 0.099, 0.097 mm: the least-squares plane
  // has dz/dx = ((0.101 + 0.097) - (0.103 + 0.099)) / 4 / 0.13 mm/m and dz/dy = ((0.101 + 0.103) -
  // (0.099 + 0.097)) / 4 / 0.13 mm/m; the tilt is atan of the gradient's length.
  const Manifest m = fixtures();
  const Recording r = parse_recording(m.files[0], m);
  const double gx = (0.198 - 0.202) / 4 / 0.13 * 1e-3, gy = (0.204 - 0.196) / 4 / 0.13 * 1e-3;
  EXPECT_NEAR(r.values(channel::plate_tilt)[1], std::atan(std::hypot(gx, gy)), 1e-12);
  EXPECT_NEAR(r.values(channel::plate_tilt)[3], 0.0, 1e-15);
}

TEST(DataParseRecording, SensorPlaneOnATiltedPlane) {
  // z = 1 mm + 0.01 x - 0.02 y at four irregular positions: the fit recovers the plane exactly.
  const SensorPlane plane({{{0.1, 0.2}, {-0.15, 0.1}, {-0.1, -0.12}, {0.14, -0.1}}});
  std::array<double, 4> z{};
  const double pos[4][2] = {{0.1, 0.2}, {-0.15, 0.1}, {-0.1, -0.12}, {0.14, -0.1}};
  for (int i = 0; i < 4; ++i) z[i] = 1e-3 + 0.01 * pos[i][0] - 0.02 * pos[i][1];
  EXPECT_NEAR(plane.fit(z).tilt, std::atan(std::hypot(0.01, 0.02)), 1e-12);
  EXPECT_THROW(SensorPlane({{{0, 0}, {1, 1}, {2, 2}, {3, 3}}}), DataError);
}

class DataParseRecordingErrors : public ::testing::Test {
 protected:
  std::string error_of(const std::string& text, const std::string& layout = "german") {
    const Manifest m = fixtures();
    ManifestFile f = m.files[0];
    f.layout = layout;
    f.path = "bad.csv";
    try {
      to_recording(parse_text_table(text, "bad.csv"), f, m);
    } catch (const ParseError& e) {
      return e.what();
    }
    return "no error";
  }
};

const std::string kHeader = "Zeit [s];Kraft [kN];Wegaufnehmer 1 [mm];Wegaufnehmer 2 [mm];Wegaufnehmer 3 [mm];Wegaufnehmer 4 [mm]\n";

TEST_F(DataParseRecordingErrors, MissingColumn) {
  const std::string e = error_of("Zeit [s];Kraft [kN];Wegaufnehmer 1 [mm];Wegaufnehmer 2 [mm];Wegaufnehmer 3 [mm]\n0;1;1;1;1\n2;2;2;2;2\n");
  EXPECT_EQ(e.rfind("bad.csv:1: missing column 'Wegaufnehmer 4' or 'S4' for sensor_4; the file has 'Zeit [s]', ", 0), 0u) << e;
}

TEST_F(DataParseRecordingErrors, NonMonotonicTime) {
  EXPECT_EQ(error_of(kHeader + "0;1;1;1;1;1\n2;1;1;1;1;1\n2;1;1;1;1;1\n"),
            "bad.csv:4:1: time 2.000000 does not increase (previous row: 2.000000)");
}

TEST_F(DataParseRecordingErrors, UnknownUnit) {
  EXPECT_EQ(error_of("Zeit [s];Kraft [kp];Wegaufnehmer 1 [mm];Wegaufnehmer 2 [mm];Wegaufnehmer 3 [mm];Wegaufnehmer 4 [mm]\n0;1;1;1;1;1\n2;1;1;1;1;1\n"),
            "bad.csv:1:2: unknown unit 'kp' in column 'Kraft [kp]' for normal_force; expected one of N, kN, KN, MN, daN");
}

TEST_F(DataParseRecordingErrors, UnitThatContradictsTheManifest) {
  const std::string e = error_of("Time [s];Normal force [N];Sensor 1 [mm];Sensor 2 [mm];Sensor 3 [mm];Sensor 4 [mm]\n0;1;1;1;1;1\n2;1;1;1;1;1\n", "english");
  EXPECT_EQ(e, "bad.csv:1:2: column 'Normal force [N]' is in N but the manifest says kN");
}

TEST_F(DataParseRecordingErrors, ColumnWithoutAnyUnit) {
  EXPECT_EQ(error_of("Zeit;Kraft [kN];Wegaufnehmer 1 [mm];Wegaufnehmer 2 [mm];Wegaufnehmer 3 [mm];Wegaufnehmer 4 [mm]\n0;1;1;1;1;1\n2;1;1;1;1;1\n"),
            "bad.csv:1:1: column 'Zeit' has no unit; give one in the manifest layout");
}

TEST_F(DataParseRecordingErrors, SurrogateFlagMustMatchTheManifest) {
  EXPECT_EQ(error_of("# source: surrogate\n" + kHeader + "0;1;1;1;1;1\n2;1;1;1;1;1\n"),
            "bad.csv:1: the file says 'source: surrogate' but the manifest lists it as experiment");
}

TEST_F(DataParseRecordingErrors, MalformedSeed) {
  EXPECT_EQ(error_of("# seed: twelve\n" + kHeader + "0;1;1;1;1;1\n2;1;1;1;1;1\n"),
            "bad.csv:1: '# seed: twelve' is not a non-negative integer");
}

TEST_F(DataParseRecordingErrors, ShearNeedsShearColumns) {
  const Manifest m = fixtures();
  ManifestFile f = m.files[0];
  f.test_kind = TestKind::shear;
  f.normal_load = 1e4;
  try {
    to_recording(parse_text_table(kHeader + "0;1;1;1;1;1\n2;1;1;1;1;1\n", "s.csv"), f, m);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "s.csv:1: layout 'german' maps no column to shear_path, which a shear test needs");
  }
}

}  // namespace
}  // namespace ballast::data
