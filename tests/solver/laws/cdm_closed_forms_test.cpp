// The CDM law on prescribed normal overlaps: the closed-form branches of
// shared/research/contact-laws.md §2.4 (to rounding) and its worked tables §2.7 (b)-(d), which are
// printed to 5-6 significant digits, so they are compared to half a unit of their last digit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ballast/dem/laws/cdm.h"

namespace ballast::dem {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double um = 1e-6, mm = 1e-3;
constexpr double r = 7 * mm;  // sphere radius of the worked examples

Material calcite() {  // the paper's Table 1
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

Material kieselkalk() {
  Material m = calcite();
  m.name = "kieselkalk";
  m.young = 30e9;
  m.density = 2660.0;
  m.sigma_max = 280e6;
  m.beta = 0.0098;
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

// A contact driven through normal overlaps only, as in the worked tables.
struct Probe {
  PairConstants c;
  ContactState s;
  ContactOutput out;
  double elastic() const { return out.kn > 0 ? out.normal_force / out.kn : 0.0; }
  const ContactOutput& at(double overlap) {
    ContactInput in;
    in.overlap = overlap;
    in.normal = Vec3::UnitZ();
    out = ConicalDamage::evaluate(c, in, s, {});
    return out;
  }
};

Probe pair(const Material& a, const Material& b, double r0) {
  return Probe{ConicalDamage::combine(a, b, r0, {}), {}, {}};
}

// Half a unit in the last printed digit of a table value with `digits` significant digits.
double printed(double value, int digits) {
  return 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(value))) - (digits - 1));
}

// The 5-digit forces of §2.7(c) and (d) sit up to 2e-5 relative off the closed forms (24.2315 N
// printed 24.232; 74.69645 N printed 74.697): the note's own last digit, so one full unit there.
double last_digit(double value, int digits) { return 2 * printed(value, digits); }

double h_of(const PairConstants& c) { return std::pow(pi * c.sigma_max / (2 * c.e_star), 2); }

TEST(CdmClosedForms, CalcitePairConstants) {
  const PairConstants c = ConicalDamage::combine(calcite(), calcite(), r / 2, {});
  // §2.7(b): E* = 31.25 GPa (exact: 60e9/(2 * 0.96)), G* = G/(2(2 - nu)) = 25e9/3.6, h = 9.09583e-4
  EXPECT_DOUBLE_EQ(c.e_star, 31.25e9);
  EXPECT_NEAR(c.g_star, 25e9 / 3.6, 1e-6);
  EXPECT_NEAR(h_of(c), 9.09583e-4, printed(9.09583e-4, 6));
  EXPECT_DOUBLE_EQ(c.beta, 0.0154);
  EXPECT_DOUBLE_EQ(c.mu0, 0.45);
}

TEST(CdmClosedForms, BetaIsYadeAlphaFacOfTheConeAngle) {
  // §2.1: beta = (1 - sin a)/sin a; the paper's 0.0154 and 0.0098 are a = 80 and 82 degrees,
  // which gives 0.015427 and 0.009828 (to the note's 5 digits).
  auto beta = [](double deg) { return (1 - std::sin(deg * pi / 180)) / std::sin(deg * pi / 180); };
  EXPECT_NEAR(beta(80), 0.015427, printed(0.015427, 5));
  EXPECT_NEAR(beta(82), 0.009828, printed(0.009828, 4));
  EXPECT_NEAR(std::asin(1 / (1 + 0.0154)) * 180 / pi, 80.0, 0.05);
  EXPECT_NEAR(std::asin(1 / (1 + 0.0098)) * 180 / pi, 82.0, 0.05);
}

TEST(CdmClosedForms, VirginElasticBranchIsHertz) {
  Probe p = pair(calcite(), calcite(), r / 2);
  const double e = p.c.e_star, r0 = p.c.r0;
  for (double d : {0.1 * um, 1 * um, 2 * um, 3 * um, 3.18 * um}) {
    p.at(d);
    // §2.4: F = (4/3) E* sqrt(R0) delta^1.5; kn secant; ks = 8 G* sqrt(R0 delta)
    EXPECT_NEAR(p.out.normal_force, 4.0 / 3.0 * e * std::sqrt(r0) * std::pow(d, 1.5), 1e-12 * p.out.normal_force);
    EXPECT_NEAR(p.out.ks, 8 * p.c.g_star * std::sqrt(r0 * d), 1e-12 * p.out.ks);
    EXPECT_FALSE(p.s.yielding);
    EXPECT_DOUBLE_EQ(p.s.radius, r0);
  }
}

TEST(CdmClosedForms, YieldOnset) {
  Probe p = pair(calcite(), calcite(), r / 2);
  const double h = h_of(p.c), r0 = p.c.r0, sigma = p.c.sigma_max, e = p.c.e_star;
  const double delta_y = h * r0;
  const double f_y = std::pow(pi, 3) * std::pow(sigma, 3) * r0 * r0 / (6 * e * e);
  // §2.7(b): delta_y = 3.18354 um, F_y = 14.0019 N
  EXPECT_NEAR(delta_y, 3.18354 * um, printed(3.18354 * um, 6));
  EXPECT_NEAR(f_y, 14.0019, printed(14.0019, 6));
  p.at(delta_y * (1 - 1e-9));
  EXPECT_FALSE(p.s.yielding);
  EXPECT_NEAR(p.out.normal_force, f_y, 1e-8 * f_y);
  p.at(delta_y * (1 + 1e-9));
  EXPECT_TRUE(p.s.yielding);
  EXPECT_NEAR(p.out.normal_force, f_y, 1e-8 * f_y);
}

TEST(CdmClosedForms, VirginPlasticBranchKeepsPeakPressureOnSigmaMax) {
  Probe p = pair(calcite(), calcite(), r / 2);
  const double h = h_of(p.c), r0 = p.c.r0, beta = p.c.beta, sigma = p.c.sigma_max, e = p.c.e_star;
  for (double d : {4 * um, 10 * um, 30 * um, 100 * um, 300 * um}) {
    p.at(d);
    SCOPED_TRACE(d);
    EXPECT_TRUE(p.s.yielding);
    // §2.4: R = (delta + R0 beta)/(h + beta), delta_e = h R, F = pi^3 sigma^3 R^2/(6 E*^2)
    const double radius = (d + r0 * beta) / (h + beta);
    EXPECT_NEAR(p.s.radius, radius, 1e-12 * radius);
    EXPECT_NEAR(p.elastic(), h * radius, 1e-9 * h * radius);
    const double f = std::pow(pi * sigma, 3) * radius * radius / (6 * e * e);
    EXPECT_NEAR(p.out.normal_force, f, 1e-9 * f);
    // p0 = (2E*/pi) sqrt(delta_e/R) = sigma_max and p_m = F/(pi R delta_e) = (2/3) sigma_max
    EXPECT_NEAR(2 * e / pi * std::sqrt(p.elastic() / p.s.radius), sigma, 1e-9 * sigma);
    EXPECT_NEAR(p.out.normal_force / (pi * p.s.radius * p.elastic()), 2.0 / 3.0 * sigma, 1e-9 * sigma);
  }
}

TEST(CdmClosedForms, UnloadingAndReloadingFollowTheFrozenRadius) {
  Probe p = pair(calcite(), calcite(), r / 2);
  const double peak = 20 * um;
  p.at(peak);
  const double radius = p.s.radius, plastic = (radius - p.c.r0) * p.c.beta, e = p.c.e_star;
  for (double d : {19 * um, 17 * um, 16 * um, 15.9 * um}) {
    p.at(d);
    SCOPED_TRACE(d);
    EXPECT_FALSE(p.s.yielding);
    EXPECT_DOUBLE_EQ(p.s.radius, radius);  // R only grows
    // §2.4: F = (4/3) E* sqrt(R) (delta - delta_p)^1.5
    const double f = 4.0 / 3.0 * e * std::sqrt(radius) * std::pow(d - plastic, 1.5);
    EXPECT_NEAR(p.out.normal_force, f, 1e-9 * f);
  }
  for (double d : {plastic * 0.999, 5 * um, 0.0}) {  // inside the permanent overlap: no force
    p.at(d);
    EXPECT_EQ(p.out.normal_force, 0.0);
    EXPECT_EQ(p.out.kn, 0.0);
    EXPECT_DOUBLE_EQ(p.s.radius, radius);  // the contact and its damage persist
  }
  p.at(18 * um);
  EXPECT_FALSE(p.s.yielding);
  EXPECT_DOUBLE_EQ(p.s.radius, radius);
  p.at(25 * um);  // beyond the old peak the virgin curve resumes
  EXPECT_TRUE(p.s.yielding);
  const double h = h_of(p.c);
  EXPECT_NEAR(p.s.radius, (25 * um + p.c.r0 * p.c.beta) / (h + p.c.beta), 1e-12);
}

TEST(CdmClosedForms, NegativeOverlapLosesTheHistory) {
  Probe p = pair(calcite(), calcite(), r / 2);
  p.at(50 * um);
  ASSERT_GT(p.s.radius, p.c.r0);
  p.at(-1e-9);
  EXPECT_EQ(p.out.normal_force, 0.0);
  p.at(2 * um);  // a new contact is undamaged: elastic from R0
  EXPECT_DOUBLE_EQ(p.s.radius, p.c.r0);
  EXPECT_NEAR(p.out.normal_force, 4.0 / 3.0 * p.c.e_star * std::sqrt(p.c.r0) * std::pow(2 * um, 1.5), 1e-9);
}

struct TableRow {
  double overlap_um, radius_mm, elastic_um, force_n, ks;
  bool yielding;
};

TEST(CdmWorkedTables, CalcitePairMonotonicLoading) {
  // §2.7(b), R [mm], delta_e [um], Fn [N], ks [N/m], each to 6 significant digits
  const TableRow rows[] = {
      {1, 3.5, 1.0, 2.46503, 3.28671e6, false},          {2, 3.5, 2.0, 6.97217, 4.64811e6, false},
      {3, 3.5, 3.0, 12.8087, 5.69275e6, false},          {5, 3.61137, 3.28484, 14.9072, 6.05091e6, true},
      {10, 3.917942, 3.56369, 17.5456, 6.56457e6, true}, {20, 4.5310785, 4.12139, 23.4669, 7.59189e6, true},
      {50, 6.37049, 5.79449, 46.3871, 1.06739e7, true},  {100, 9.43617, 8.58298, 101.776, 1.58105e7, true},
  };
  Probe p = pair(calcite(), calcite(), r / 2);
  for (const TableRow& t : rows) {
    SCOPED_TRACE(t.overlap_um);
    p.at(t.overlap_um * um);
    EXPECT_EQ(p.s.yielding, t.yielding);
    EXPECT_NEAR(p.s.radius / mm, t.radius_mm, printed(t.radius_mm, 6));
    EXPECT_NEAR(p.elastic() / um, t.elastic_um, printed(t.elastic_um, 6));
    EXPECT_NEAR(p.out.normal_force, t.force_n, printed(t.force_n, 6));
    EXPECT_NEAR(p.out.ks, t.ks, printed(t.ks, 6));
  }
}

TEST(CdmWorkedTables, CalcitePairUnloadingFrom20umAndReloading) {
  Probe p = pair(calcite(), calcite(), r / 2);
  p.at(20 * um);
  // §2.7(b): R frozen at 4.5310785 mm, delta_p = 15.8786 um
  EXPECT_NEAR(p.s.radius / mm, 4.5310785, printed(4.5310785, 8));
  EXPECT_NEAR((p.s.radius - p.c.r0) * p.c.beta / um, 15.8786, printed(15.8786, 6));
  const std::pair<double, double> unload[] = {{19, 15.4672}, {18, 8.66604}, {17, 3.33062}, {16, 0.118623}};
  for (auto [d, f] : unload) {
    p.at(d * um);
    EXPECT_NEAR(p.out.normal_force, f, printed(f, 6)) << d << " um";
  }
  p.at(15.87 * um);
  EXPECT_EQ(p.out.normal_force, 0.0);
  p.at(18 * um);
  EXPECT_NEAR(p.out.normal_force, 8.66604, printed(8.66604, 6));
  p.at(20 * um);
  EXPECT_NEAR(p.out.normal_force, 23.4669, printed(23.4669, 6));
  p.at(25 * um);  // yield again: 26.7498 N, R = 4.8376468 mm
  EXPECT_TRUE(p.s.yielding);
  EXPECT_NEAR(p.out.normal_force, 26.7498, printed(26.7498, 6));
  EXPECT_NEAR(p.s.radius / mm, 4.8376468, printed(4.8376468, 8));
}

TEST(CdmWorkedTables, CalcitePairAfter100umPeak) {
  Probe p = pair(calcite(), calcite(), r / 2);
  p.at(100 * um);
  // §2.7(b): R = 9.43617 mm, delta_p = 91.417 um, elastic rebound 8.58 um
  const double plastic = (p.s.radius - p.c.r0) * p.c.beta;
  EXPECT_NEAR(p.s.radius / mm, 9.43617, printed(9.43617, 6));
  EXPECT_NEAR(plastic / um, 91.417, printed(91.417, 5));
  EXPECT_NEAR((100 * um - plastic) / um, 8.58, printed(8.58, 3));
  p.at(plastic * (1 - 1e-9));
  EXPECT_EQ(p.out.normal_force, 0.0);
  p.at(plastic + 1 * um);  // 1 um of elastic overlap on the frozen radius
  EXPECT_NEAR(p.out.normal_force, 4.0 / 3.0 * p.c.e_star * std::sqrt(p.s.radius) * std::pow(1 * um, 1.5), 1e-6);
}

TEST(CdmWorkedTables, CalciteAgainstSteelWall) {
  // §2.7(c): Hertzian wall (refR = 1e8 r) so R0 ~ 7 mm; plain steel against CDM calcite
  Probe p = pair(steel(), calcite(), 1e8 * r * r / (1e8 * r + r));
  EXPECT_NEAR(p.c.e_star, 48.5248e9, printed(48.5248e9, 6));
  EXPECT_NEAR(p.c.g_star, 10.6365e9, printed(10.6365e9, 6));
  EXPECT_NEAR(h_of(p.c), 3.77237e-4, printed(3.77237e-4, 6));
  EXPECT_NEAR(h_of(p.c) * p.c.r0 / um, 2.6407, printed(2.6407, 5));
  EXPECT_NEAR(std::pow(pi * p.c.sigma_max, 3) * p.c.r0 * p.c.r0 / (6 * p.c.e_star * p.c.e_star), 23.228,
              printed(23.228, 5));
  EXPECT_DOUBLE_EQ(p.c.mu0, 0.2);  // min of 0.45 and 0.2, and constant against a plain material
  EXPECT_EQ(p.c.c1, 0.0);
  const double loading[][3] = {{5, 24.232, 7.1495}, {20, 31.105, 8.1003}, {50, 47.422, 10.0018}, {100, 82.234, 13.1709}};
  for (const auto& t : loading) {
    p.at(t[0] * um);
    EXPECT_NEAR(p.out.normal_force, t[1], last_digit(t[1], 5)) << t[0] << " um";
    EXPECT_NEAR(p.s.radius / mm, t[2], printed(t[2], 5)) << t[0] << " um";
  }
  EXPECT_NEAR((p.s.radius - p.c.r0) * p.c.beta / um, 95.03, printed(95.03, 4));
}

TEST(CdmWorkedTables, KieselkalkPair) {
  // §2.7(d): E* = 15.625 GPa, h = 7.92348e-4, delta_y = 2.7732 um, F_y = 5.692 N
  Probe p = pair(kieselkalk(), kieselkalk(), r / 2);
  EXPECT_DOUBLE_EQ(p.c.e_star, 15.625e9);
  EXPECT_NEAR(h_of(p.c), 7.92348e-4, printed(7.92348e-4, 6));
  EXPECT_NEAR(h_of(p.c) * p.c.r0 / um, 2.7732, printed(2.7732, 5));
  EXPECT_NEAR(std::pow(pi * p.c.sigma_max, 3) * p.c.r0 * p.c.r0 / (6 * p.c.e_star * p.c.e_star), 5.692,
              printed(5.692, 4));
  const double loading[][3] = {{5, 6.396, 4}, {20, 12.211, 5}, {50, 29.431, 5}, {100, 74.697, 5}};
  for (const auto& t : loading) {
    p.at(t[0] * um);
    EXPECT_NEAR(p.out.normal_force, t[1], last_digit(t[1], static_cast<int>(t[2]))) << t[0] << " um";
  }
}

}  // namespace
}  // namespace ballast::dem
