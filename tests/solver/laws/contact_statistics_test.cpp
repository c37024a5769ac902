// Fig. 11's contact statistics with YADE's definitions (shared/research/contact-laws.md §2.6):
// hand-counted lists.
#include <gtest/gtest.h>

#include "ballast/dem/laws/contact_statistics.h"

namespace ballast::dem {
namespace {

// Pairs: (normal set?, yielding, sliding, normal force)
PairList pairs(std::initializer_list<std::tuple<bool, bool, bool, double>> rows) {
  PairList pl;
  pl.resize(rows.size());
  std::size_t p = 0;
  for (const auto& [touching, yielding, sliding, fn] : rows) {
    if (touching) pl.state[p].normal = Vec3::UnitZ();
    pl.state[p].yielding = yielding;
    pl.state[p].sliding = sliding;
    pl.normal_force[p] = fn;
    ++p;
  }
  return pl;
}

TEST(ContactStatistics, CountsEveryContactIncludingZeroForceOnes) {
  const PairList spheres = pairs({
      {true, true, false, 30.0},
      {true, false, true, 10.0},
      {true, true, true, 0.0},     // inside the permanent overlap, flags kept from its last loaded step
      {false, true, true, 99.0},   // a neighbour that does not touch: not a contact
      {true, false, false, 20.0},
  });
  const ContactStatistics s = contact_statistics(spheres);
  EXPECT_EQ(s.contacts, 4u);
  EXPECT_DOUBLE_EQ(s.yielding_ratio(), 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(s.sliding_ratio(), 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(s.mean_normal_force(), 60.0 / 4.0);
}

TEST(ContactStatistics, SphereAndWallListsAdd) {
  ContactStatistics s = contact_statistics(pairs({{true, true, false, 4.0}}));
  s += contact_statistics(pairs({{true, false, false, 2.0}, {true, false, true, 0.0}}));
  EXPECT_EQ(s.contacts, 3u);
  EXPECT_DOUBLE_EQ(s.yielding_ratio(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.sliding_ratio(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.mean_normal_force(), 2.0);
}

TEST(ContactStatistics, NoContactsGiveZeros) {
  const ContactStatistics s = contact_statistics(pairs({{false, true, true, 5.0}}));
  EXPECT_EQ(s.contacts, 0u);
  EXPECT_EQ(s.yielding_ratio(), 0.0);
  EXPECT_EQ(s.sliding_ratio(), 0.0);
  EXPECT_EQ(s.mean_normal_force(), 0.0);
}

}  // namespace
}  // namespace ballast::dem
