// Pairs that YADE's CDM Ip2 functors refuse (shared/research/contact-laws.md §2.1) must be refused
// here too, with a message naming the pair and the parameter; law options are checked by name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "ballast/dem/law_registry.h"
#include "ballast/dem/laws/cdm.h"

namespace ballast::dem {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

Material calcite() {
  Material m;
  m.name = "calcite";
  m.young = 60e9;
  m.poisson = 0.2;
  m.friction = 0.45;
  m.density = 2822.2;
  m.sigma_max = 600e6;
  m.beta = 0.0154;
  return m;
}

Material steel() {
  Material m;
  m.name = "steel";
  m.young = 200e9;
  m.poisson = 0.28;
  m.friction = 0.2;
  m.density = 7833.34;
  return m;
}

std::string refusal(const Material& a, const Material& b) {
  try {
    ConicalDamage::combine(a, b, 3.5e-3, {});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CdmValidation, TablesOneParametersAreAccepted) {
  EXPECT_EQ(refusal(calcite(), calcite()), "");
  EXPECT_EQ(refusal(steel(), calcite()), "");
  EXPECT_EQ(refusal(calcite(), steel()), "");
}

TEST(CdmValidation, PaperConfigurationPairsAreAccepted) {
  // config/paper.json: each CDM ballast against itself and against the box
  const Study study = load_study(std::filesystem::path(BALLAST_SOURCE_DIR) / "config/paper.json");
  const Material& box = study.material(study.box_material);
  for (const char* name : {"calcite", "kieselkalk"}) {
    const Material& m = study.material(name);
    EXPECT_EQ(refusal(m, m), "") << name;
    EXPECT_EQ(refusal(box, m), "") << name;
    EXPECT_EQ(ConicalDamage::combine(m, m, 3.5e-3, {}).beta, m.beta.value());
  }
}

TEST(CdmValidation, BetaOutsideTheConeAngleRange) {
  // beta = (1 - sin a)/sin a maps a in (0, pi/2) onto (0, inf)
  for (double beta : {0.0, -0.01, std::numeric_limits<double>::infinity(), std::nan("")}) {
    Material m = calcite();
    m.beta = beta;
    EXPECT_THAT(refusal(m, m), AllOf(HasSubstr("'calcite'-'calcite'"), HasSubstr("beta"), HasSubstr("(0, pi/2)")))
        << beta;
    EXPECT_THAT(refusal(steel(), m), HasSubstr("beta")) << beta;
  }
}

TEST(CdmValidation, SigmaMaxNotPositive) {
  for (double s : {0.0, -1e6}) {
    Material m = calcite();
    m.sigma_max = s;
    EXPECT_THAT(refusal(m, m), AllOf(HasSubstr("sigma_max"), HasSubstr("must be > 0"))) << s;
  }
}

TEST(CdmValidation, SigmaMaxNotBelowThePairsEStar) {
  Material m = calcite();
  m.sigma_max = 40e9;  // below E = 60 GPa, as the material check demands, but above E* = 31.25 GPa
  EXPECT_THAT(refusal(m, m), AllOf(HasSubstr("sigma_max = 4e+10 Pa"), HasSubstr("E* = 3.125e+10 Pa")));
  m.sigma_max = 31.25e9;  // equality is refused as well
  EXPECT_THAT(refusal(m, m), HasSubstr("E*"));
}

TEST(CdmValidation, NegativeFrictionParameters) {
  Material m = calcite();
  m.c1 = -0.1;
  EXPECT_THAT(refusal(m, m), AllOf(HasSubstr("c1"), HasSubstr(">= 0")));
  m.c1 = 0.5;
  m.c2 = -1e-9;
  EXPECT_THAT(refusal(m, m), AllOf(HasSubstr("c2"), HasSubstr(">= 0")));
}

TEST(CdmValidation, ZeroFrictionAndZeroPoissonAgainstAPlainMaterial) {
  Material m = calcite();
  m.friction = 0;
  EXPECT_THAT(refusal(m, m), HasSubstr("friction"));
  Material s = steel();
  s.poisson = 0;
  EXPECT_THAT(refusal(s, calcite()), AllOf(HasSubstr("'steel'-'calcite'"), HasSubstr("Poisson")));
}

TEST(CdmValidation, RegisteredAndOptionsChecked) {
  const auto laws = registered_laws();
  EXPECT_NE(std::find(laws.begin(), laws.end(), "cdm"), laws.end());
  EXPECT_STREQ(make_force_loop("cdm", nlohmann::json::object(), "scenario.law")->law(), "cdm");
  EXPECT_NO_THROW(ConicalDamage::parse(nlohmann::json{{"law", "cdm"}}, "scenario.law"));
  try {
    ConicalDamage::parse(nlohmann::json{{"sigma_max", 1e8}}, "scenario.law");
    FAIL() << "an option was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("scenario.law.sigma_max"), HasSubstr("material parameters")));
  }
  EXPECT_THROW(ConicalDamage::parse(nlohmann::json::array(), "scenario.law"), ConfigError);
}

TEST(CdmCombination, CdmPairTakesTheWeakerValues) {
  Material a = calcite(), b = calcite();
  b.name = "kieselkalk";
  b.young = 30e9;
  b.sigma_max = 280e6;
  b.beta = 0.0098;
  a.c1 = 0.5;
  a.c2 = 5e-9;
  b.c1 = 0.8;
  b.c2 = 2e-8;
  const PairConstants c = ConicalDamage::combine(a, b, 3.5e-3, {});
  // YADE: sigma_max = min, alpha = min (so beta = max), c1 = min, c2 = min, mu = tan(min angle)
  EXPECT_EQ(c.sigma_max, 280e6);
  EXPECT_EQ(c.beta, 0.0154);
  EXPECT_EQ(c.c1, 0.5);
  EXPECT_EQ(c.c2, 5e-9);
  // Mindlin's G*: 1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b with G = E/(2(1 + nu))
  EXPECT_NEAR(c.g_star, 1.0 / (1.8 / 25e9 + 1.8 / 12.5e9), 1e-3);
}

TEST(CdmCombination, PlainPairIsHertzMindlinWithoutYield) {
  Material s = steel(), t = steel();
  t.name = "other";
  t.young = 100e9;
  t.poisson = 0.3;
  const PairConstants c = ConicalDamage::combine(s, t, 1e-3, {});
  EXPECT_EQ(c.sigma_max, 0.0);  // no yielding
  // YADE 2023.02a's MindlinPhys: kso = 8 sqrt(R) G*, Mindlin's G* (data/hm_wall_* record it)
  const double g_star = 1.0 / (1.72 / (200e9 / 2.56) + 1.7 / (100e9 / 2.6));
  EXPECT_NEAR(c.kso, 8 * std::sqrt(1e-3) * g_star, 1e-9 * c.kso);
  ContactState st;
  ContactInput in;
  in.overlap = 1e-4;
  in.normal = Vec3::UnitZ();
  const ContactOutput out = ConicalDamage::evaluate(c, in, st, {});
  EXPECT_NEAR(out.normal_force, c.kno * std::pow(1e-4, 1.5), 1e-9 * out.normal_force);
  EXPECT_FALSE(st.yielding);
}

}  // namespace
}  // namespace ballast::dem
