// data/surrogate/ is what make-surrogate writes for config/paper.json: regenerating gives the same
// numbers (the generator line may differ in its code version only).
#include <gtest/gtest.h>

#include "ballast/data/parse_recording.h"
#include "surrogate_fixture.h"

namespace ballast::data::testing {
namespace {

TEST(DataBundledSurrogate, MatchesAFreshGeneration) {
  const auto bundled_dir = std::filesystem::path(BALLAST_SOURCE_DIR) / "data" / "surrogate";
  const Manifest bundled = load_manifest(bundled_dir / "manifest.json");
  const auto& fresh = paper_surrogate_set();
  ASSERT_EQ(bundled.files.size(), fresh.manifest.files.size());
  for (std::size_t i = 0; i < bundled.files.size(); ++i) {
    EXPECT_EQ(bundled.files[i].path, fresh.manifest.files[i].path);
    const Recording a = parse_recording(bundled.files[i], bundled);
    const Recording& b = fresh.recordings[i];
    EXPECT_EQ(a.meta.seed, b.meta.seed);
    ASSERT_EQ(a.channels().size(), b.channels().size());
    for (const auto& c : b.channels()) {
      const auto& va = a.values(c.name);
      ASSERT_EQ(va.size(), c.values.size()) << bundled.files[i].path << " " << c.name;
      // The files hold 1 N, 1 um and 0.1 um resolution: equal to the last printed digit.
      for (std::size_t k = 0; k < va.size(); ++k) ASSERT_NEAR(va[k], c.values[k], 1e-9 + 1e-12 * std::abs(c.values[k]));
    }
  }
}

}  // namespace
}  // namespace ballast::data::testing
