// The CDM law against YADE 2023.02a's Law2_ScGeom_MindlinPhysCDM_HertzMindlinCDM on the
// single-contact histories of data/ (scripts/oracles/yade/single_contact.py; README there).
#include <gtest/gtest.h>

#include "ballast/dem/laws/cdm.h"
#include "oracle_compare.h"

namespace ballast::dem::oracle {
namespace {

constexpr const char* kCdmCases[] = {
    "cdm_sphere_normal",  "cdm_sphere_slide", "cdm_sphere_slide_sdf", "cdm_sphere_mixed_sdf",
    "cdm_wall_normal",    "cdm_wall_slide",   "cdm_wall_slide_sdf",   "cdm_wall_default_normal",
    "cdm_check_sphere",   "cdm_check_wall",
};

class CdmYadeOracle : public ::testing::TestWithParam<const char*> {};

TEST(CdmYadeOracleData, MadeByYade202302a) { EXPECT_EQ(data_suite().yade_version, "2023.02a"); }

TEST_P(CdmYadeOracle, PairConstantsEqualYadeIp2) {
  const Case& c = data_suite().get(GetParam());
  const auto& m = data_suite().materials;
  const double r0 = c.yade_phys.at("refR1").get<double>() * c.yade_phys.at("refR2").get<double>() /
                    (c.yade_phys.at("refR1").get<double>() + c.yade_phys.at("refR2").get<double>());
  const PairConstants pc = ConicalDamage::combine(m.at(c.bodies[0].material), m.at(c.bodies[1].material), r0, {});
  const nlohmann::json& y = c.yade_phys;
  // YADE's values are the same closed forms in double precision: agreement to rounding.
  constexpr double tight = 1e-12;
  EXPECT_NEAR(pc.e_star, y.at("E").get<double>(), tight * y.at("E").get<double>());
  EXPECT_NEAR(pc.g_star, y.at("G").get<double>(), tight * y.at("G").get<double>());
  EXPECT_NEAR(pc.r0, y.at("R0").get<double>(), tight * y.at("R0").get<double>());
  EXPECT_NEAR(pc.sigma_max, y.at("sigmaMax").get<double>(), tight * y.at("sigmaMax").get<double>());
  // YADE recomputes alphaFac from asin(1/(1+beta)); the round trip costs a few ulps of 1 before
  // the subtraction, ~1e-14 relative in beta.
  EXPECT_NEAR(pc.beta, y.at("alphaFac").get<double>(), 1e-12 * y.at("alphaFac").get<double>());
  EXPECT_NEAR(pc.mu0, y.at("mu0").get<double>(), tight);
  EXPECT_DOUBLE_EQ(pc.c1, y.at("c1").get<double>());
  EXPECT_DOUBLE_EQ(pc.c2, y.at("c2").get<double>());
  EXPECT_NEAR(pc.kno, y.at("kno").get<double>(), tight * y.at("kno").get<double>());
  EXPECT_NEAR(pc.kso, y.at("kso").get<double>(), tight * y.at("kso").get<double>());
}

TEST_P(CdmYadeOracle, HistoryEqualsYade) {
  const Case& c = data_suite().get(GetParam());
  const std::vector<Replayed> got = replay<ConicalDamage>(data_suite(), c, {});
  expect_same_geometry(c, got);
  if (HasFatalFailure()) return;
  const Peaks p = peaks(c);
  for (std::size_t k = 0; k < got.size(); ++k) {
    const Row& y = c.rows[k];
    if (!y.real) continue;
    const Replayed& r = got[k];
    SCOPED_TRACE(c.name + " step " + std::to_string(y.step));
    ASSERT_TRUE(close(r.out.normal_force * r.geometry.input.normal, y.normal_force, p.force));
    ASSERT_TRUE(close(r.out.shear_force, y.shear_force, p.force));
    ASSERT_TRUE(close(r.state.shear_force, y.shear_elastic, p.force));
    ASSERT_TRUE(close(r.out.kn, y.kn, p.stiffness));
    ASSERT_TRUE(close(r.out.ks, y.ks, p.stiffness));
    ASSERT_TRUE(close(r.state.radius, y.radius, p.radius));
    ASSERT_TRUE(close(r.state.mu, y.mu, 1.0));
    ASSERT_EQ(r.state.yielding, y.yielding);
    ASSERT_EQ(r.state.sliding, y.sliding);
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, CdmYadeOracle, ::testing::ValuesIn(kCdmCases),
                         [](const auto& info) { return std::string(info.param); });

// The histories must exercise what the issue lists, or a pass would mean little.
TEST(CdmYadeOracleData, CoversYieldUnloadReloadSlidingAndSeparation) {
  const Case& normal = data_suite().get("cdm_sphere_normal");
  int yielding_runs = 0, zero_force_steps = 0, contacts = 0;
  bool was_yielding = false, was_real = false;
  for (const Row& r : normal.rows) {
    if (r.real && !was_real) ++contacts;
    if (r.real && r.yielding && !was_yielding) ++yielding_runs;
    if (r.real && r.normal_force.norm() == 0 && r.overlap > 0) ++zero_force_steps;
    was_yielding = r.real && r.yielding;
    was_real = r.real;
  }
  EXPECT_GE(yielding_runs, 2);     // virgin loading, then reloading past the old peak
  EXPECT_GT(zero_force_steps, 0);  // unloaded into the permanent overlap
  EXPECT_EQ(contacts, 2);          // separation erased the contact, then a fresh one
  int sliding = 0;
  double mu_min = 1e9, mu_max = 0;
  for (const Row& r : data_suite().get("cdm_sphere_slide_sdf").rows) {
    if (!r.real || r.normal_force.norm() == 0) continue;
    sliding += r.sliding;
    mu_min = std::min(mu_min, r.mu);
    mu_max = std::max(mu_max, r.mu);
  }
  EXPECT_GT(sliding, 10);
  EXPECT_GT(mu_max - mu_min, 0.1);  // stress-dependent friction really varies
}

}  // namespace
}  // namespace ballast::dem::oracle
