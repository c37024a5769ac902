#include <gtest/gtest.h>

#include <fstream>

#include "ballast/config.h"

namespace {

const std::string kPaper = std::string(BALLAST_SOURCE_DIR) + "/config/paper.json";

nlohmann::json paper_json() {
  std::ifstream in(kPaper);
  return nlohmann::json::parse(in);
}

// Expects parse_study to fail with a message containing every fragment.
void expect_error(const nlohmann::json& doc, std::initializer_list<std::string> fragments) {
  try {
    ballast::parse_study(doc, "test.json");
    FAIL() << "expected a ConfigError";
  } catch (const ballast::ConfigError& e) {
    for (const auto& f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos)
        << "message '" << e.what() << "' lacks '" << f << "'";
  }
}

TEST(Config, PaperTable1InSI) {
  ballast::Study s = ballast::load_study(kPaper);
  // Table 1 of the paper.
  const auto& c = s.material("calcite");
  EXPECT_DOUBLE_EQ(c.young, 60e9);
  EXPECT_DOUBLE_EQ(c.poisson, 0.2);
  EXPECT_DOUBLE_EQ(c.friction, 0.45);
  EXPECT_DOUBLE_EQ(*c.sigma_max, 600e6);
  EXPECT_DOUBLE_EQ(*c.beta, 0.0154);
  EXPECT_DOUBLE_EQ(c.density, 2822.2);
  const auto& k = s.material("kieselkalk");
  EXPECT_DOUBLE_EQ(k.young, 30e9);
  EXPECT_DOUBLE_EQ(*k.sigma_max, 280e6);
  EXPECT_DOUBLE_EQ(*k.beta, 0.0098);
  EXPECT_DOUBLE_EQ(k.density, 2660.0);
  const auto& st = s.material("steel");
  EXPECT_DOUBLE_EQ(st.young, 200e9);
  EXPECT_DOUBLE_EQ(st.poisson, 0.28);
  EXPECT_DOUBLE_EQ(st.friction, 0.2);
  EXPECT_DOUBLE_EQ(st.density, 7833.34);
  EXPECT_FALSE(st.sigma_max.has_value());
  // Sect. 4: the HM comparison set.
  EXPECT_DOUBLE_EQ(s.material("calcite_hm").young, 150e9);
  // Sect. 2, 3.1 and 3.3.
  ASSERT_EQ(s.clump.size(), 3u);
  EXPECT_DOUBLE_EQ(s.clump[0].radius, 7e-3);
  EXPECT_DOUBLE_EQ(s.clump[1].radius, 5.8e-3);
  EXPECT_DOUBLE_EQ(s.clump[2].radius, 5e-3);
  EXPECT_DOUBLE_EQ(s.specimen.mass, 26.0);
  EXPECT_DOUBLE_EQ(s.specimen.target_porosity, 0.446);
  EXPECT_DOUBLE_EQ(s.specimen.precompaction_speed, 0.05);
  EXPECT_DOUBLE_EQ(s.specimen.precompaction_force, 3000.0);
  EXPECT_DOUBLE_EQ(s.specimen.box.split_height, 0.1);
  EXPECT_EQ(s.compression.levels, (std::vector<double>{10e3, 15e3, 20e3, 25e3, 30e3}));
  EXPECT_EQ(s.compression.cycles, 4);
  EXPECT_DOUBLE_EQ(s.compression.hold, 60.0);
  EXPECT_DOUBLE_EQ(s.compression.long_hold, 120.0);
  EXPECT_EQ(s.shear.normal_loads, (std::vector<double>{10e3, 20e3, 30e3}));
  EXPECT_DOUBLE_EQ(s.shear.path, 0.03);
  EXPECT_NEAR(s.shear.speed, 1e-3 / 60, 1e-18);
  EXPECT_EQ(s.repeats, 3);
  EXPECT_EQ(s.recordings.record, 1423742);
  ASSERT_EQ(s.models.size(), 3u);
  EXPECT_EQ(s.models.at("calcite_hm").law, "hertz_mindlin");
  EXPECT_EQ(s.models.at("calcite_hm").ballast, "calcite");
}

TEST(Config, QuickProfileIsAMergePatch) {
  ballast::Study full = ballast::load_study(kPaper, "full");
  ballast::Study quick = ballast::load_study(kPaper, "quick");
  EXPECT_LT(quick.specimen.box.length, full.specimen.box.length);
  EXPECT_LT(quick.specimen.mass, full.specimen.mass);
  // Keys the patch leaves alone keep the base value.
  EXPECT_EQ(quick.material("calcite"), full.material("calcite"));
  EXPECT_DOUBLE_EQ(quick.specimen.precompaction_speed, 0.05);
  EXPECT_EQ(quick.repeats, 2);
  // Quick's box is 120/300 of the paper's length and 100/200 of its height.
  EXPECT_DOUBLE_EQ(full.comparison.force, 1);
  EXPECT_DOUBLE_EQ(quick.comparison.force, (0.3 * 0.3) / (quick.specimen.box.length * quick.specimen.box.width));
  EXPECT_DOUBLE_EQ(quick.comparison.vertical, full.specimen.box.height / quick.specimen.box.height);
  EXPECT_DOUBLE_EQ(quick.comparison.horizontal, full.specimen.box.length / quick.specimen.box.length);
}

TEST(Config, UnknownProfileNamesTheChoices) {
  EXPECT_THROW(
      {
        try {
          ballast::load_study(kPaper, "huge");
        } catch (const ballast::ConfigError& e) {
          EXPECT_NE(std::string(e.what()).find("quick"), std::string::npos);
          throw;
        }
      },
      ballast::ConfigError);
}

TEST(Config, UnknownKeyNamesItsPath) {
  auto doc = paper_json();
  doc["materials"]["calcite"]["youngs"] = "60 GPa";
  expect_error(doc, {"test.json", "/materials/calcite/youngs", "unknown key"});
}

TEST(Config, WrongTypeNamesItsPath) {
  auto doc = paper_json();
  doc["workflow"]["repeats"]["full"] = "three";
  expect_error(doc, {"/workflow/repeats/full", "integer"});
  doc = paper_json();
  doc["workflow"]["repeats"].erase("quick");
  expect_error(doc, {"/workflow/repeats/quick", "missing"});
  doc = paper_json();
  doc["materials"]["calcite"]["young"] = true;
  expect_error(doc, {"/materials/calcite/young", "number or a string"});
}

TEST(Config, WrongUnitIsRejected) {
  auto doc = paper_json();
  doc["materials"]["kieselkalk"]["young"] = "30 kN";
  expect_error(doc, {"/materials/kieselkalk/young", "\"kN\"", "pressure"});
  doc = paper_json();
  doc["specimen"]["mass"] = "26 kg/m3";
  expect_error(doc, {"/specimen/mass", "mass unit"});
}

TEST(Config, PhysicallyInvalidValues) {
  auto doc = paper_json();
  doc["materials"]["calcite"]["poisson"] = 0.5;
  expect_error(doc, {"/materials/calcite/poisson", "(0, 0.5)"});
  doc = paper_json();
  doc["materials"]["calcite"]["poisson"] = -0.1;
  expect_error(doc, {"/materials/calcite/poisson"});
  doc = paper_json();
  doc["materials"]["steel"]["young"] = 0;
  expect_error(doc, {"/materials/steel/young", "> 0"});
  doc = paper_json();
  doc["materials"]["calcite"]["sigma_max"] = "70 GPa";
  expect_error(doc, {"/materials/calcite/sigma_max", "below Young"});
  doc = paper_json();
  doc["specimen"]["mass"] = "-26 kg";
  expect_error(doc, {"/specimen/mass", "> 0"});
  doc = paper_json();
  doc["materials"]["calcite"]["c1"] = -0.2;
  expect_error(doc, {"/materials/calcite/c1", ">= 0"});
  doc = paper_json();
  doc["materials"]["calcite"].erase("beta");
  expect_error(doc, {"/materials/calcite/beta", "both"});
}

// The pre-compaction friction is optional: absent, the ballast keeps its own friction.
TEST(Config, PrecompactionFrictionIsOptionalAndChecked) {
  EXPECT_FALSE(ballast::load_study(kPaper).specimen.precompaction_friction.has_value());
  auto doc = paper_json();
  doc["specimen"]["precompaction"]["friction"] = 0.2;
  EXPECT_DOUBLE_EQ(ballast::parse_study(doc, "test.json").specimen.precompaction_friction.value(), 0.2);
  doc["specimen"]["precompaction"]["friction"] = -0.1;
  expect_error(doc, {"/specimen/precompaction/friction", "> 0"});
}

TEST(Config, MissingKeyAndDanglingReference) {
  auto doc = paper_json();
  doc["shear"].erase("speed");
  expect_error(doc, {"/shear/speed", "missing"});
  doc = paper_json();
  doc["ballasts"] = {"granite"};
  expect_error(doc, {"/ballasts", "granite"});
}

TEST(Config, ModelsReferToKnownMaterialsAndBallasts) {
  auto doc = paper_json();
  doc["models"]["calcite_hm"]["material"] = "basalt";
  expect_error(doc, {"/models/calcite_hm/material", "basalt"});
  doc = paper_json();
  doc["models"]["calcite_hm"]["ballast"] = "kieselkalk";
  expect_error(doc, {"/models/calcite_hm/ballast", "<ballast>_<variant>"});
}

TEST(Config, InvalidJsonGivesLineAndColumn) {
  const std::string path = "bad_config.json";
  std::ofstream(path) << "{\n  \"repeats\": 3,\n  oops\n}\n";
  try {
    ballast::load_study(path);
    FAIL();
  } catch (const ballast::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_config.json:3:"), std::string::npos) << e.what();
  }
}

TEST(Config, QuantityParsing) {
  // Conversions by definition of the units.
  EXPECT_DOUBLE_EQ(ballast::parse_quantity("1 mm/min", "velocity", "x"), 1e-3 / 60);
  EXPECT_DOUBLE_EQ(ballast::parse_quantity("2 min", "time", "x"), 120);
  EXPECT_DOUBLE_EQ(ballast::parse_quantity(42.5, "force", "x"), 42.5);
  EXPECT_DOUBLE_EQ(ballast::parse_quantity("3", "force", "x"), 3);
  EXPECT_THROW(ballast::parse_quantity("3 kN extra", "force", "x"), ballast::ConfigError);
  EXPECT_THROW(ballast::parse_quantity("kN", "force", "x"), ballast::ConfigError);
}

}  // namespace
