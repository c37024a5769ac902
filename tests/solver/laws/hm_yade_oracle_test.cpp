// The Hertz-Mindlin law against YADE 2023.02a's Ip2_FrictMat_FrictMat_MindlinPhys and
// Law2_ScGeom_MindlinPhys_Mindlin on the single-contact histories of data/
// (scripts/oracles/yade/single_contact.py; README there).
#include <gtest/gtest.h>

#include "ballast/dem/laws/hertz_mindlin.h"
#include "oracle_compare.h"

namespace ballast::dem::oracle {
namespace {

constexpr const char* kHmCases[] = {
    "hm_sphere_normal", "hm_sphere_slide", "hm_sphere_slide_damped", "hm_wall_normal", "hm_wall_slide",
};

HertzMindlin::Params params_of(const Case& c) {
  return HertzMindlin::parse(c.betan > 0 ? nlohmann::json{{"betan", c.betan}} : nlohmann::json(), c.name);
}

class HmYadeOracle : public ::testing::TestWithParam<const char*> {};

TEST_P(HmYadeOracle, PairConstantsEqualYadeIp2) {
  const Case& c = data_suite().get(GetParam());
  const auto& m = data_suite().materials;
  const nlohmann::json& y = c.yade_phys;
  const double r1 = y.at("refR1"), r2 = y.at("refR2");
  const PairConstants pc =
      HertzMindlin::combine(m.at(c.bodies[0].material), m.at(c.bodies[1].material), r1 * r2 / (r1 + r2), params_of(c));
  constexpr double tight = 1e-12;  // the same closed forms in double precision
  EXPECT_NEAR(pc.kno, y.at("kno").get<double>(), tight * y.at("kno").get<double>());
  EXPECT_NEAR(pc.kso, y.at("kso").get<double>(), tight * y.at("kso").get<double>());
  EXPECT_NEAR(pc.mu0, y.at("mu").get<double>(), tight);
}

TEST_P(HmYadeOracle, HistoryEqualsYade) {
  const Case& c = data_suite().get(GetParam());
  const std::vector<Replayed> got = replay<HertzMindlin>(data_suite(), c, params_of(c));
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
    ASSERT_EQ(r.state.sliding, y.sliding);
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, HmYadeOracle, ::testing::ValuesIn(kHmCases),
                         [](const auto& info) { return std::string(info.param); });

TEST(HmYadeOracleData, DampedCaseIsDampedAndSlides) {
  int damped = 0, sliding = 0;
  for (const Row& r : data_suite().get("hm_sphere_slide_damped").rows) {
    damped += r.real && r.normal_viscous.norm() > 0;
    sliding += r.real && r.sliding;
  }
  EXPECT_GT(damped, 100);
  EXPECT_GT(sliding, 10);
}

}  // namespace
}  // namespace ballast::dem::oracle
