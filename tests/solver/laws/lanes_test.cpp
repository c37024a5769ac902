// The laws over a pack of contacts (solver/include/ballast/dem/lanes.h) give, lane by lane, the
// bits the same law gives on one contact. The expected numbers are the one-contact law's own; the
// test fails where a selection takes the wrong side or a lane's operations run in another order.
// The contacts take every branch: new and old, sticking and sliding, damped and not, below and at
// the yield stress, with and without stress-dependent friction, inside the permanent overlap, and
// (for the CDM, which erases the history there) apart. Both sides run the same template, so what
// this checks is the pack side (masks, selections, lanes) against the one-contact side; the law
// itself is checked against YADE 2023.02a by the oracle tests beside this file. The packs are as
// wide as this test's build makes them (2 lanes without -march=native).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "ballast/dem/contact/force_loop.h"
#include "ballast/dem/laws/cdm.h"
#include "ballast/dem/laws/hertz_mindlin.h"

namespace ballast::dem {
namespace {

struct Contact {
  PairConstants c;
  ContactInput in;
  ContactState s;
};

Vec3 unit(std::mt19937_64& g) {
  std::normal_distribution<double> n;
  const Vec3 v(n(g), n(g), n(g));
  return v / v.norm();
}

std::vector<Contact> contacts(std::uint64_t seed, bool may_be_apart) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto pick = [&](double p) { return u(g) < p; };
  std::vector<Contact> all(64 * pack_width);
  for (Contact& k : all) {
    k.c.e_star = 31.25e9;
    k.c.g_star = 13.0e9;
    k.c.r0 = 3e-3 * (1 + u(g));
    k.c.kno = 4.0 / 3.0 * k.c.e_star * std::sqrt(k.c.r0);
    k.c.kso = 8.0 * k.c.g_star * std::sqrt(k.c.r0);
    k.c.mu0 = 0.45;
    k.c.c1 = pick(0.5) ? 0.5 : 0.0;
    k.c.c2 = pick(0.5) ? 1e-8 : 0.0;
    k.c.sigma_max = pick(0.7) ? 600e6 : 0.0;
    k.c.beta = 0.0154;
    k.c.damping_n = pick(0.5) ? 0.2 : 0.0;
    k.c.damping_s = pick(0.5) ? 0.3 : 0.0;
    k.in.overlap = (may_be_apart && pick(0.1) ? -1e-6 : 1e-4) * u(g);
    k.in.normal = unit(g);
    k.in.shear_increment = 1e-6 * u(g) * unit(g);
    k.in.tilt_axis = 1e-3 * u(g) * unit(g);
    k.in.twist_axis = 1e-3 * u(g) * unit(g);
    k.in.normal_velocity = 0.1 * (u(g) - 0.5);
    k.in.tangential_velocity = 0.1 * u(g) * unit(g);
    k.in.reduced_mass = 1e-3 * (1 + u(g));
    const bool old = pick(0.8);
    k.s.normal = old ? unit(g) : Vec3::Zero();
    k.s.shear_force = old ? Vec3(50.0 * u(g) * unit(g)) : Vec3::Zero();
    k.s.radius = old && pick(0.5) ? k.c.r0 * (1 + 3 * u(g)) : 0.0;  // grown: some inside the permanent overlap
    k.s.mu = old ? 0.45 : 0.0;
    k.s.yielding = old && pick(0.5);
    k.s.sliding = old && pick(0.5);
    k.s.rolling_moment = old ? Vec3(u(g), 0, 0) : Vec3::Zero();
  }
  return all;
}

template <class F>
Pack lanes(const std::vector<Contact>& all, std::size_t first, F of) {
  return Pack([&](auto l) { return static_cast<double>(of(all[first + l])); });
}
template <class F>
V3<Pack> lanes3(const std::vector<Contact>& all, std::size_t first, F of) {
  return {lanes(all, first, [&](const Contact& k) { return of(k).x(); }),
          lanes(all, first, [&](const Contact& k) { return of(k).y(); }),
          lanes(all, first, [&](const Contact& k) { return of(k).z(); })};
}

void expect_bits(double scalar, double lane, const char* what, std::size_t contact) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(scalar), std::bit_cast<std::uint64_t>(lane))
      << what << " of contact " << contact << ": " << scalar << " one at a time, " << lane << " in a lane";
}
void expect_bits(const Vec3& scalar, const V3<Pack>& lane, std::size_t l, const char* what, std::size_t contact) {
  expect_bits(scalar.x(), lane.x[l], what, contact);
  expect_bits(scalar.y(), lane.y[l], what, contact);
  expect_bits(scalar.z(), lane.z[l], what, contact);
}

// Counts of the branches the contacts took one at a time, so that the test shows it reached them.
struct Branches {
  int sliding = 0, yielding = 0, unloaded = 0;
};

template <class Law>
Branches expect_lanes_equal_one_at_a_time(const std::vector<Contact>& all, const typename Law::Params& params) {
  Branches taken;
  for (std::size_t first = 0; first < all.size(); first += pack_width) {
    PairConstantsOf<Pack> c;
    detail::each_constant([&](double PairConstants::*from, Pack PairConstantsOf<Pack>::*to) {
      c.*to = lanes(all, first, [&](const Contact& k) { return k.c.*from; });
    });
    ContactInputOf<Pack> in;
    in.overlap = lanes(all, first, [](const Contact& k) { return k.in.overlap; });
    in.normal = lanes3(all, first, [](const Contact& k) { return k.in.normal; });
    in.shear_increment = lanes3(all, first, [](const Contact& k) { return k.in.shear_increment; });
    in.tilt_axis = lanes3(all, first, [](const Contact& k) { return k.in.tilt_axis; });
    in.twist_axis = lanes3(all, first, [](const Contact& k) { return k.in.twist_axis; });
    in.normal_velocity = lanes(all, first, [](const Contact& k) { return k.in.normal_velocity; });
    in.tangential_velocity = lanes3(all, first, [](const Contact& k) { return k.in.tangential_velocity; });
    in.reduced_mass = lanes(all, first, [](const Contact& k) { return k.in.reduced_mass; });
    ContactStateOf<Pack> s;
    s.shear_force = lanes3(all, first, [](const Contact& k) { return k.s.shear_force; });
    s.normal = lanes3(all, first, [](const Contact& k) { return k.s.normal; });
    s.radius = lanes(all, first, [](const Contact& k) { return k.s.radius; });
    s.mu = lanes(all, first, [](const Contact& k) { return k.s.mu; });
    s.yielding = lanes(all, first, [](const Contact& k) { return k.s.yielding; }) != 0;
    s.sliding = lanes(all, first, [](const Contact& k) { return k.s.sliding; }) != 0;
    s.rolling_moment = lanes3(all, first, [](const Contact& k) { return k.s.rolling_moment; });
    const ContactOutputOf<Pack> out = Law::evaluate(c, in, s, params);
    for (std::size_t l = 0; l < pack_width; ++l) {
      const std::size_t at = first + l;
      ContactState one = all[at].s;
      const ContactOutput o = Law::evaluate(all[at].c, all[at].in, one, params);
      taken.sliding += one.sliding;
      taken.yielding += one.yielding;
      taken.unloaded += o.normal_force == 0;
      expect_bits(o.normal_force, out.normal_force[l], "normal force", at);
      expect_bits(o.shear_force, out.shear_force, l, "shear force", at);
      expect_bits(o.kn, out.kn[l], "kn", at);
      expect_bits(o.ks, out.ks[l], "ks", at);
      expect_bits(one.shear_force, s.shear_force, l, "kept shear force", at);
      expect_bits(one.normal, s.normal, l, "kept normal", at);
      expect_bits(one.rolling_moment, s.rolling_moment, l, "kept rolling moment", at);
      expect_bits(one.radius, s.radius[l], "radius", at);
      expect_bits(one.mu, s.mu[l], "friction", at);
      EXPECT_EQ(one.yielding, s.yielding[l]) << "yielding of contact " << at;
      EXPECT_EQ(one.sliding, s.sliding[l]) << "sliding of contact " << at;
    }
  }
  return taken;
}

TEST(ContactLanes, HertzMindlinInLanesGivesTheBitsOfOneContactAtATime) {
  const std::vector<Contact> all = contacts(1, false);
  const Branches viscous = expect_lanes_equal_one_at_a_time<HertzMindlin>(all, HertzMindlin::Params{});
  HertzMindlin::Params tsuji;
  tsuji.restitution = 0.5;
  const Branches restitution = expect_lanes_equal_one_at_a_time<HertzMindlin>(all, tsuji);
  EXPECT_GT(viscous.sliding, 10);
  EXPECT_LT(viscous.sliding, static_cast<int>(all.size()) - 10);
  EXPECT_GT(restitution.sliding, 10);
}

TEST(ContactLanes, ConicalDamageInLanesGivesTheBitsOfOneContactAtATime) {
  const std::vector<Contact> all = contacts(2, true);
  const Branches taken = expect_lanes_equal_one_at_a_time<ConicalDamage>(all, ConicalDamage::Params{});
  const int n = static_cast<int>(all.size());
  EXPECT_GT(taken.sliding, 10);
  EXPECT_LT(taken.sliding, n - 10);
  EXPECT_GT(taken.yielding, 10);
  EXPECT_LT(taken.yielding, n - 10);
  EXPECT_GT(taken.unloaded, 10);  // apart, or inside the permanent overlap
  EXPECT_LT(taken.unloaded, n - 10);
}

}  // namespace
}  // namespace ballast::dem
