// The catalogue: registration, configuration, what each mechanism switches on.
#include <algorithm>

#include <gtest/gtest.h>

#include "ballast/dem/mechanisms/frame_deflection.h"
#include "ballast/dem/mechanisms/mechanism.h"

namespace ballast::dem {
namespace {

ModelVariant hertz_mindlin_variant() {
  ModelVariant v;
  // Sect. 4's Hertz-Mindlin set for Calcite.
  v.ballast = {"calcite_hm", 150e9, 0.2, 0.45, 2822.2, std::nullopt, std::nullopt, 0, 0};
  v.law = "hertz_mindlin";
  return v;
}

TEST(DiagnosisMechanisms, CatalogueHoldsEachWithADescription) {
  std::vector<std::string> names;
  for (const Mechanism* m : registered_mechanisms()) {
    names.push_back(m->name());
    EXPECT_GT(m->description().size(), 200u) << m->name();
    EXPECT_FALSE(m->parameters(hertz_mindlin_variant()).empty()) << m->name();
  }
  EXPECT_EQ(names, (std::vector<std::string>{"abrasion", "contact_creep", "contact_yielding", "frame_compliance", "plate_tilt",
                                             "rolling_resistance", "stress_dependent_friction"}));
  try {
    find_mechanism("plate_wobble");
    FAIL() << "an unknown mechanism was found";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("contact_yielding"), std::string::npos);
  }
}

TEST(DiagnosisMechanisms, EveryPartnerIsAParameterOfItsOwnOrOfTheModel) {
  const ModelVariant v = hertz_mindlin_variant();
  for (const Mechanism* m : registered_mechanisms()) {
    const auto params = m->parameters(v);
    for (const std::string& partner : m->partners()) {
      EXPECT_NE(partner, params.front().name) << m->name() << ": the main parameter is refitted anyway";
      const bool own = std::any_of(params.begin(), params.end(), [&](const auto& p) { return p.name == partner; });
      if (!own) {
        EXPECT_NO_THROW(find_model_parameter(partner)) << m->name() << ": " << partner;
      }
    }
  }
  EXPECT_EQ(find_mechanism("contact_yielding").partners(), (std::vector<std::string>{"beta", "young"}));
  const ModelParameter& young = find_model_parameter("young");
  EXPECT_EQ(v.ballast.*(young.field), 150e9);
  EXPECT_LT(young.lo, 20e9);  // ballast rock: 20-100 GPa
  EXPECT_GT(young.hi, 150e9);
  try {
    find_model_parameter("poisson");
    FAIL() << "an unknown model parameter was found";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("young, friction"), std::string::npos) << e.what();
  }
}

TEST(DiagnosisMechanisms, YieldingTurnsHertzMindlinIntoTheCdmWithThePapersFirstTry) {
  ModelVariant v = hertz_mindlin_variant();
  apply_mechanisms(v, {{"contact_yielding", nlohmann::json::object()}}, "test");
  EXPECT_EQ(v.law, "cdm");
  EXPECT_DOUBLE_EQ(*v.ballast.sigma_max, 150e9 / 100);  // Sect. 4: sigma_max = E/100 ...
  EXPECT_DOUBLE_EQ(*v.ballast.beta, 0.01);              // ... and beta = 0.01 as a first try
}

TEST(DiagnosisMechanisms, ParametersWithUnitsAndClearErrors) {
  ModelVariant v = hertz_mindlin_variant();
  apply_mechanisms(v, {{"contact_yielding", {{"sigma_max", "600 MPa"}}}, {"contact_creep", {{"creep_time", "50 ms"}}},
                       {"frame_compliance", {{"compliance", "2 um/kN"}}}},
                   "test");
  EXPECT_DOUBLE_EQ(*v.ballast.sigma_max, 600e6);
  EXPECT_EQ(v.law, "cdm_creep");
  EXPECT_DOUBLE_EQ(v.law_options.at("creep_time").get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(v.frame_compliance, 2e-9);
  ModelVariant w = hertz_mindlin_variant();
  EXPECT_THROW(apply_mechanisms(w, {{"contact_creep", nlohmann::json::object()}}, "test"), ConfigError);  // no CDM
  try {
    apply_mechanisms(w, {{"frame_compliance", {{"stiffness", 1}}}}, "cfg.mechanisms");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cfg.mechanisms.frame_compliance.stiffness"), std::string::npos) << e.what();
  }
  EXPECT_THROW(apply_mechanisms(w, {{"frame_compliance", {{"compliance", "2 kN"}}}}, "t"), ConfigError);
  EXPECT_THROW(apply_mechanisms(w, {{"frame_compliance", {{"compliance", -1}}}}, "t"), ConfigError);
}

TEST(DiagnosisMechanisms, RollingResistanceSurvivesTheSwitchToTheCdmAndCreep) {
  ModelVariant v = hertz_mindlin_variant();
  v.law_options = {{"betan", 0.1}};
  apply_mechanisms(v, {{"rolling_resistance", {{"coefficient", 0.15}}}}, "test");
  EXPECT_EQ(v.law, "hertz_mindlin");
  EXPECT_DOUBLE_EQ(v.law_options.at("rolling_resistance").at("coefficient").get<double>(), 0.15);
  apply_mechanisms(v, {{"contact_yielding", nlohmann::json::object()}, {"contact_creep", nlohmann::json::object()}},
                   "test");
  EXPECT_EQ(v.law, "cdm_creep");
  EXPECT_FALSE(v.law_options.contains("betan"));  // a Hertz-Mindlin option
  EXPECT_DOUBLE_EQ(v.law_options.at("rolling_resistance").at("coefficient").get<double>(), 0.15);
  EXPECT_DOUBLE_EQ(v.law_options.at("creep_time").get<double>(), 1.0);
  EXPECT_THROW(apply_mechanisms(v, {{"rolling_resistance", {{"coefficient", 0.5}}}}, "test"), ConfigError);
}

TEST(DiagnosisMechanisms, FrictionOnHertzMindlinKeepsContactsElastic) {
  ModelVariant v = hertz_mindlin_variant();
  apply_mechanisms(v, {{"stress_dependent_friction", {{"c1", 0.2}, {"c2", 1e-8}}}}, "test");
  EXPECT_EQ(v.law, "cdm");
  EXPECT_DOUBLE_EQ(v.ballast.c1, 0.2);
  // 0.9 of the ballast pair's E* = E / (2 (1 - nu^2)): no Hertz contact gets near it.
  EXPECT_DOUBLE_EQ(*v.ballast.sigma_max, 0.9 * 150e9 / (2 * (1 - 0.04)));
}

TEST(DiagnosisMechanisms, FrameDeflectionAddsComplianceTimesForce) {
  Recording r;
  r.set(channel::normal_force, "N", {100, 1100, 600});
  r.set(channel::vertical_path, "m", {0, 1e-4, 2e-4});
  add_frame_deflection(r, 1e-9);
  const auto& p = r.values(channel::vertical_path);
  EXPECT_DOUBLE_EQ(p[0], 0);
  EXPECT_DOUBLE_EQ(p[1], 1e-4 + 1e-6);  // 1000 N above the start x 1 um/kN
  EXPECT_DOUBLE_EQ(p[2], 2e-4 + 0.5e-6);
}

}  // namespace
}  // namespace ballast::dem
