#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ballast/paper/plot.h"

namespace fs = std::filesystem;
using ballast::paper::FigureSpec;

namespace {

ballast::Recording shear(double load, int repeat, ballast::Source source) {
  ballast::Recording r;
  r.meta.source = source;
  r.meta.ballast = "calcite";
  r.meta.test_kind = ballast::TestKind::shear;
  r.meta.normal_load = load;
  r.meta.repeat = repeat;
  std::vector<double> x, f;
  for (int i = 0; i <= 30; ++i) {
    x.push_back(i * 1e-3);
    f.push_back(load * (1 - std::exp(-i / 5.0)));
  }
  r.set(ballast::channel::shear_path, "m", x);
  r.set(ballast::channel::shear_force, "N", f);
  return r;
}

const char* kSpec = R"({
  "title": "shear force",
  "panels": [{"title": "Calcite",
    "x": {"channel": "shear_path", "scale": 1000, "label": "shear path [mm]"},
    "y": {"channel": "shear_force", "scale": 0.001, "label": "shear force [kN]"},
    "series": [{"files": "rec/shear-*.h5", "label": "{normal_load_kN} kN", "colour_by": "normal_load"}]}]
})";

class FigureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("fig-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "rec");
  }
  fs::path dir_;
};

TEST_F(FigureTest, SurrogateInputsAreLabelledAndLoadsGetOneEntryEach) {
  ballast::write_hdf5(shear(10e3, 1, ballast::Source::surrogate), dir_ / "rec/shear-10-1.h5");
  ballast::write_hdf5(shear(10e3, 2, ballast::Source::surrogate), dir_ / "rec/shear-10-2.h5");
  ballast::write_hdf5(shear(20e3, 1, ballast::Source::surrogate), dir_ / "rec/shear-20-1.h5");
  const FigureSpec spec = ballast::paper::parse_figure_spec(nlohmann::json::parse(kSpec), "spec");
  const auto data = ballast::paper::load_figure_data(spec, dir_, "spec");
  ASSERT_TRUE(data.any_surrogate());
  const std::string g = ballast::paper::gnuplot_script(spec, data, "svg", "out.svg", "out.dat");
  EXPECT_NE(g.find("SURROGATE RECORDINGS"), std::string::npos);
  EXPECT_NE(g.find("title \"10 kN (surrogate)\""), std::string::npos) << g;
  EXPECT_NE(g.find("title \"20 kN (surrogate)\""), std::string::npos) << g;
  // Three curves, two legend entries: the second 10 kN test is drawn untitled in the same colour.
  EXPECT_EQ(std::count(g.begin(), g.end(), '\n') > 0, true);
  EXPECT_NE(g.find("index 1 using 1:2 with lines lc 1 notitle"), std::string::npos) << g;
  EXPECT_NE(g.find("index 2 using 1:2 with lines lc 2 title"), std::string::npos) << g;
}

TEST_F(FigureTest, DrawsNonEmptyPngAndSvg) {
  ballast::write_hdf5(shear(30e3, 1, ballast::Source::simulation), dir_ / "rec/shear-30-1.h5");
  const FigureSpec spec = ballast::paper::parse_figure_spec(nlohmann::json::parse(kSpec), "spec");
  const auto data = ballast::paper::load_figure_data(spec, dir_, "spec");
  EXPECT_FALSE(data.any_surrogate());
  ballast::paper::draw_figure(spec, data, dir_ / "fig");
  for (const char* ext : {".png", ".svg", ".json"}) {
    ASSERT_TRUE(fs::exists(dir_ / (std::string("fig") + ext))) << ext;
    EXPECT_GT(fs::file_size(dir_ / (std::string("fig") + ext)), 100u) << ext;
  }
  std::ifstream png(dir_ / "fig.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST_F(FigureTest, BadSpecsNameTheirPath) {
  auto j = nlohmann::json::parse(kSpec);
  j["panels"][0]["series"][0]["style"] = "bars";
  try {
    ballast::paper::parse_figure_spec(j, "fig6.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fig6.json: /panels/0/series/0/style"), std::string::npos) << e.what();
  }
  const FigureSpec spec = ballast::paper::parse_figure_spec(nlohmann::json::parse(kSpec), "spec");
  EXPECT_THROW(ballast::paper::load_figure_data(spec, dir_, "spec"), std::runtime_error);  // no file matches
}

}  // namespace
