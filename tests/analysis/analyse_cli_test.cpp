// The `analyse` program end to end on recordings written to a temporary directory.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/recording.h"
#include "synthetic.h"

namespace ballast::analysis {
namespace {

namespace fs = std::filesystem;

class AnalysisCli : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    // The process id keeps concurrent runs from two build directories apart.
    dir = fs::temp_directory_path() / ("analyse_cli_" + std::to_string(getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  int run(const std::string& args) const {
    const std::string cmd = std::string(ANALYSE_EXE) + " " + args + " 2> " + (dir / "stderr.txt").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string stderr_text() const {
    std::ifstream in(dir / "stderr.txt");
    return {std::istreambuf_iterator<char>(in), {}};
  }
  nlohmann::json json(const std::string& name) const { return nlohmann::json::parse(std::ifstream(dir / name)); }

  std::string compression(const std::string& name, std::size_t shift, const std::string& ballast = "calcite",
                          double path_scale = 1.0) const {
    const auto p = testing::compression_programme(
        300e6, 0.015e-3, [shift](int c, int l) { return std::size_t(3 + (c + l + shift) % 4 + shift); });
    Recording r;
    r.meta.source = Source::surrogate;
    r.meta.ballast = ballast;
    r.meta.test_kind = TestKind::compression;
    r.set(channel::time, "s", p.time);
    r.set(channel::normal_force, "N", p.force);
    std::vector<double> path = p.path;
    for (double& x : path) x *= path_scale;
    r.set(channel::vertical_path, "m", path);
    write_hdf5(r, dir / name);
    return (dir / name).string();
  }

  // Dilation slope tan(20 deg) after 10 mm and shear force Fn tan(55 deg) after 15 mm.
  std::string shear(const std::string& name, double force_offset) const {
    const double fn = 20e3, t20 = std::tan(20 * std::numbers::pi / 180), t55 = std::tan(55 * std::numbers::pi / 180);
    std::vector<double> x, f, v;
    for (int k = 0; k <= 3600; ++k) {
      const double s = k * 30e-3 / 3600;
      x.push_back(s);
      f.push_back((s < 15e-3 ? fn * t55 * s / 15e-3 : fn * t55) + force_offset);
      v.push_back(s < 10e-3 ? 0.0 : -t20 * (s - 10e-3));
    }
    Recording r;
    r.meta.source = Source::surrogate;
    r.meta.ballast = "kieselkalk";
    r.meta.test_kind = TestKind::shear;
    r.meta.normal_load = fn;
    r.set(channel::shear_path, "m", x);
    r.set(channel::shear_force, "N", f);
    r.set(channel::vertical_path, "m", v);
    write_hdf5(r, dir / name);
    return (dir / name).string();
  }
};

TEST_F(AnalysisCli, CompressionMedianAndMetrics) {
  // Three timings of one curve with B = 300 kN/mm and 0.015 mm between cycles (synthetic.h): the
  // median and every reference choice give exactly these values.
  const std::string a = compression("a.h5", 0), b = compression("b.h5", 1), c = compression("c.h5", 2);
  ASSERT_EQ(run("compression " + a + " " + b + " " + c + " --search exact --median " + (dir / "m.h5").string() +
                " --metrics " + (dir / "m.json").string()),
            0)
      << stderr_text();
  const nlohmann::json m = json("m.json");
  EXPECT_NEAR(m["median"]["B_kN_per_mm"].get<double>(), 300.0, 1e-6);
  EXPECT_NEAR(m["median"]["settlement_median_mm"].get<double>(), 0.015, 1e-9);
  EXPECT_NEAR(m["median"]["initial_path_mm"].get<double>(), 0.098, 1e-9);  // 0.98 * 30 kN / B
  EXPECT_EQ(m["tests"].size(), 3u);
  EXPECT_EQ(m["reference_influence"]["per_reference"].size(), 3u);
  EXPECT_NEAR(m["reference_influence"]["B_kN_per_mm"]["range"].get<double>(), 0.0, 1e-6);
  const Recording med = read_hdf5(dir / "m.h5");
  const std::size_t ref = m["reference"]["index"].get<std::size_t>();
  const Recording reference = read_hdf5(std::vector<std::string>{a, b, c}[ref]);
  EXPECT_EQ(med.values(channel::normal_force), reference.values(channel::normal_force));
  EXPECT_EQ(med.values(channel::time), reference.values(channel::time));
}

TEST_F(AnalysisCli, ShearMedianAndAngles) {
  // Tests offset by -50, 0 and +50 N: the median is the middle curve; psi = 20 deg,
  // phi = atan(tan 55 deg) = 55 deg (analytic, see shear()).
  const std::string a = shear("a.h5", -50), b = shear("b.h5", 0), c = shear("c.h5", 50);
  ASSERT_EQ(run("shear " + a + " " + b + " " + c + " --median " + (dir / "m.h5").string() + " --metrics " +
                (dir / "m.json").string()),
            0)
      << stderr_text();
  const nlohmann::json m = json("m.json");
  EXPECT_NEAR(m["median"]["psi_deg"].get<double>(), 20.0, 1e-6);
  EXPECT_NEAR(m["median"]["phi_deg"].get<double>(), 55.0, 1e-6);
  EXPECT_NEAR(m["normal_load_kN"].get<double>(), 20.0, 1e-12);
  EXPECT_TRUE(read_hdf5(dir / "m.h5").has("contributors"));
}

TEST_F(AnalysisCli, CompareGivesEquation1) {
  // Simulated path 1.1 times the measured one, other holds: eps_rel = 0.1 (see comparison_test).
  const std::string e = compression("e.h5", 0), s = compression("s.h5", 2, "calcite", 1.1);
  ASSERT_EQ(run("compare --search exact --experiment " + e + " --simulation " + s + " --metrics " +
                (dir / "c.json").string()),
            0)
      << stderr_text();
  EXPECT_NEAR(json("c.json")["errors"]["eps_rel_vertical_path"].get<double>(), 0.1, 1e-9);
}

TEST_F(AnalysisCli, CompareScalesAReducedBoxSimulation) {
  // A "simulation" that is the measured shear test with forces / 6.25, shear path / 2.5 and vertical
  // path / 2: scaled back by those factors it is the measurement itself, so both errors are 0 and
  // psi, phi equal the measured 20 and 55 deg (analytic, see shear()).
  const std::string e = shear("e.h5", 0);
  Recording sim = read_hdf5(e);
  const auto divide = [&](const char* name, double f) {
    std::vector<double> v = sim.values(name);
    for (double& x : v) x /= f;
    sim.set(name, sim.channel(name).unit, v);
  };
  divide(channel::shear_force, 6.25);
  divide(channel::shear_path, 2.5);
  divide(channel::vertical_path, 2.0);
  sim.meta.normal_load /= 6.25;
  write_hdf5(sim, dir / "s.h5");
  ASSERT_EQ(run("compare --experiment " + e + " --simulation " + (dir / "s.h5").string() +
                " --scale-force 6.25 --scale-horizontal 2.5 --scale-vertical 2 --metrics " + (dir / "c.json").string()),
            0)
      << stderr_text();
  const nlohmann::json c = json("c.json");
  EXPECT_NEAR(c["errors"]["eps_rel_dilation"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(c["errors"]["eps_rel_shear_force"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(c["simulation_metrics"]["psi_deg"].get<double>(), 20.0, 1e-6);
  EXPECT_NEAR(c["simulation_metrics"]["phi_deg"].get<double>(), 55.0, 1e-6);
  // Unscaled, the simulation ends at 12 mm, before the 15-25 mm window: a clear error, not a number.
  EXPECT_EQ(run("compare --experiment " + e + " --simulation " + (dir / "s.h5").string() + " --metrics " +
                (dir / "u.json").string()),
            1);
  EXPECT_FALSE(fs::exists(dir / "u.json"));
}

TEST_F(AnalysisCli, BadInputFailsClearlyAndWritesNothing) {
  const std::string a = compression("a.h5", 0), k = compression("k.h5", 1, "kieselkalk");
  const std::string out = (dir / "m.json").string();
  EXPECT_EQ(run("compression " + a + " " + k + " --metrics " + out), 1);
  EXPECT_NE(stderr_text().find("ballast"), std::string::npos) << stderr_text();
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("compression " + a + " --reference 7 --metrics " + out), 1);
  EXPECT_NE(stderr_text().find("--reference"), std::string::npos) << stderr_text();
  EXPECT_EQ(run("compression " + a + " --B-window 40 50 --metrics " + out), 1);  // no samples in the window
  EXPECT_NE(stderr_text().find("B:"), std::string::npos) << stderr_text();
  EXPECT_FALSE(fs::exists(out));
  std::ofstream(dir / "junk.h5") << "not hdf5";
  EXPECT_EQ(run("shear " + (dir / "junk.h5").string() + " --metrics " + out), 1);
  EXPECT_NE(stderr_text().find("junk.h5"), std::string::npos) << stderr_text();
  EXPECT_NE(run("compression " + (dir / "missing.h5").string()), 0);
}

}  // namespace
}  // namespace ballast::analysis
