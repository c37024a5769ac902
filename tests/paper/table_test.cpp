#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ballast/paper/paper_tables.h"
#include "ballast/recording.h"

namespace fs = std::filesystem;

namespace {

const std::string kSource = BALLAST_SOURCE_DIR;

nlohmann::json reference() {
  std::ifstream in(kSource + "/paper/reference.json");
  return nlohmann::json::parse(in);
}

class TablesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("tables-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ballast::Recording exp;
    exp.meta.source = ballast::Source::surrogate;
    exp.set(ballast::channel::time, "s", {0, 1});
    ballast::write_hdf5(exp, dir_ / "exp.h5");
    study_ = ballast::load_study(kSource + "/config/paper.json");
    for (const auto& [model, m] : study_.models) {
      write(ballast::paper::compression_comparison(dir_, model),
            {{"experiment", (dir_ / "exp.h5").string()},
             {"experiment_metrics", {{"B_kN_per_mm", 346.0}}},
             {"simulation_metrics", {{"B_kN_per_mm", 350.4}}},
             {"errors", {{"eps_rel_vertical_path", 0.0002}}}});
      for (size_t i = 1; i <= 3; ++i)
        write(ballast::paper::shear_comparison(dir_, model, i),
              {{"experiment", (dir_ / "exp.h5").string()},
               {"experiment_metrics", {{"psi_deg", 20.0 + i}, {"phi_deg", 58.0}}},
               {"simulation_metrics", {{"psi_deg", 19.0}, {"phi_deg", 57.0}}},
               {"errors", {{"eps_rel_dilation", 0.1}, {"eps_rel_shear_force", 0.2}}}});
    }
  }
  static void write(const fs::path& p, const nlohmann::json& j) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << j.dump();
  }
  fs::path dir_;
  ballast::Study study_;
};

TEST_F(TablesTest, Table2CellsSitBesideThePaper) {
  const auto t = ballast::paper::table2_compression({reference(), study_, dir_});
  ASSERT_EQ(t.rows.size(), 3u);  // calcite, kieselkalk, calcite_hm
  EXPECT_EQ(t.rows[0].keys[0], "Calcite (CDM)");
  // Paper Table 2: Calcite sim B = 356 kN/mm; ours 350.4, so the difference is -5.6.
  ASSERT_TRUE(t.rows[0].cells[1].difference());
  EXPECT_DOUBLE_EQ(*t.rows[0].cells[1].difference(), 350.4 - 356.0);
  // Sect. 4: the HM slope is 321 kN/mm.
  EXPECT_DOUBLE_EQ(*t.rows[2].cells[1].paper, 321.0);
  EXPECT_TRUE(t.all_cells_finite());
  const std::string md = ballast::paper::to_markdown(t);
  EXPECT_NE(md.find("| Calcite (CDM) | 346 | 346 | +0 | 350 | 356 | -6 |"), std::string::npos) << md;
  EXPECT_NE(md.find("SURROGATE"), std::string::npos);
}

TEST_F(TablesTest, Table3MatchesRowsByLoadPosition) {
  const auto t = ballast::paper::table3_dilation({reference(), study_, dir_});
  ASSERT_EQ(t.rows.size(), 9u);
  // Paper Table 3, Kieselkalk at 10 kN: exp psi 26.9 deg.
  EXPECT_EQ(t.rows[3].keys[0], "Kieselkalk (CDM)");
  EXPECT_EQ(t.rows[3].keys[1], "10 kN");
  EXPECT_DOUBLE_EQ(*t.rows[3].cells[0].paper, 26.9);
  EXPECT_DOUBLE_EQ(*t.rows[3].cells[0].ours, 21.0);
  // No published HM dilation angles.
  EXPECT_FALSE(t.rows[6].cells[0].paper.has_value());
  const std::string csv = ballast::paper::to_csv(t);
  EXPECT_NE(csv.find("model,F_n,exp psi [deg],exp psi [deg] (paper)"), std::string::npos) << csv;
  EXPECT_NE(ballast::paper::to_latex(t).find("\\begin{tabular}"), std::string::npos);
}

TEST_F(TablesTest, MissingComparisonNamesTheFile) {
  fs::remove(ballast::paper::shear_comparison(dir_, "kieselkalk_cdm", 2));
  try {
    ballast::paper::table4_friction({reference(), study_, dir_});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("kieselkalk_cdm/shear_2.json"), std::string::npos) << e.what();
  }
}

TEST_F(TablesTest, NullMetricIsNotFinite) {
  write(ballast::paper::compression_comparison(dir_, "calcite_cdm"),
        {{"experiment", (dir_ / "exp.h5").string()},
         {"experiment_metrics", {{"B_kN_per_mm", nullptr}}},
         {"simulation_metrics", {{"B_kN_per_mm", 350.4}}},
         {"errors", {{"eps_rel_vertical_path", 0.0002}}}});
  EXPECT_FALSE(ballast::paper::table2_compression({reference(), study_, dir_}).all_cells_finite());
}

TEST_F(TablesTest, Table1ComesFromTheConfiguration) {
  const auto t = ballast::paper::table1_materials({reference(), study_, dir_});
  ASSERT_EQ(t.rows.size(), 3u);
  for (const auto& row : t.rows)
    for (const auto& c : row.cells) {
      if (!c.paper) continue;
      EXPECT_NEAR(*c.difference(), 0.0, 1e-9) << row.keys[0];  // config holds Table 1
    }
}

}  // namespace
