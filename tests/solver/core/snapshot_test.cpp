// A run restarted from a snapshot continues bit for bit; bad snapshot files are refused by name.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "scenes.h"

namespace ballast::dem {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ballast_snapshot_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// A plate that moves down at a speed that halves every 500 calls: stateful, like a servo.
class HalvingPlate : public WallDriver {
 public:
  Vec3 velocity(const WallGroup&, double, double) override {
    ++calls_;
    return Vec3(0, 0, -0.5 / static_cast<double>(1 << (calls_ / 500)));
  }
  nlohmann::json save() const override { return {{"calls", calls_}}; }
  void load(const nlohmann::json& j) override { calls_ = j.at("calls").get<int>(); }

 private:
  int calls_ = 0;
};

Simulation scene_with_plate() {
  Simulation sim = testing::shaking_pile(5e-4);
  const auto plate = sim.add_wall_group("plate");
  sim.add_wall(Wall{.centre = Vec3(0.083, 0.083, 0.05), .normal = -Vec3::UnitZ(), .u = Vec3::UnitX(),
                    .v = -Vec3::UnitY(), .material = sim.material_id("steel"), .group = plate});
  sim.set_driver(plate, std::make_shared<HalvingPlate>());
  sim.set_numerical_damping(0.2);
  return sim;
}

// HDF5's earliest file format caps an attribute at 64 KiB; a checkpoint's metadata grows with the
// servo's history (the quick workflow's compression checkpoint failed with "cannot write attribute").
TEST(SolverSnapshot, MetadataLargerThanACompactAttributeRoundTrips) {
  const Simulation sim = scene_with_plate();
  const std::string history(200 * 1024, 'x');
  const fs::path file = scratch("large_meta.h5");
  sim.save_snapshot(file, {{"history", history}});
  nlohmann::json user;
  Simulation::load_snapshot(file, &user);
  EXPECT_EQ(user.at("history").get<std::string>().size(), history.size());
}

TEST(SolverSnapshot, RestartContinuesBitForBit) {
  Simulation straight = scene_with_plate();
  straight.run(1500);
  const fs::path file = scratch("mid.h5");
  straight.save_snapshot(file, {{"phase", "compaction"}});
  straight.run(1500);

  nlohmann::json user;
  Simulation resumed = Simulation::load_snapshot(file, &user);
  EXPECT_EQ(user.at("phase"), "compaction");
  resumed.set_driver(resumed.wall_group_id("plate"), std::make_shared<HalvingPlate>());
  resumed.run(1500);

  EXPECT_GT(straight.contact_statistics().contacts, 50u);
  EXPECT_EQ(resumed.step_count(), straight.step_count());
  EXPECT_EQ(resumed.time(), straight.time());
  EXPECT_EQ(resumed.list_builds(), straight.list_builds());
  for (std::size_t c = 0; c < straight.clumps().size(); ++c) {
    ASSERT_EQ(resumed.clumps().position[c], straight.clumps().position[c]) << c;
    ASSERT_EQ(resumed.clumps().velocity[c], straight.clumps().velocity[c]) << c;
    ASSERT_EQ(resumed.clumps().orientation[c].coeffs(), straight.clumps().orientation[c].coeffs()) << c;
    ASSERT_EQ(resumed.clumps().angular_momentum[c], straight.clumps().angular_momentum[c]) << c;
  }
  for (std::size_t p = 0; p < straight.sphere_pairs().size(); ++p)
    ASSERT_EQ(resumed.sphere_pairs().state[p].shear_force, straight.sphere_pairs().state[p].shear_force) << p;
  for (std::size_t g = 0; g < straight.wall_groups().size(); ++g) {
    EXPECT_EQ(resumed.wall_groups()[g].displacement, straight.wall_groups()[g].displacement) << g;
    EXPECT_EQ(resumed.wall_groups()[g].force, straight.wall_groups()[g].force) << g;
  }
  fs::remove(file);
}

TEST(SolverSnapshot, RefusesFilesThatAreNotSnapshots) {
  EXPECT_THROW(Simulation::load_snapshot(scratch("missing.h5")), std::runtime_error);
  const fs::path text = scratch("text.h5");
  std::ofstream(text) << "not hdf5";
  try {
    Simulation::load_snapshot(text);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(text.string()), std::string::npos) << e.what();
  }
  // A truncated snapshot.
  Simulation sim = testing::shaking_pile(5e-4);
  sim.run(10);
  const fs::path good = scratch("good.h5"), cut = scratch("cut.h5");
  sim.save_snapshot(good);
  fs::copy_file(good, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(good) / 2);
  EXPECT_THROW(Simulation::load_snapshot(cut), std::runtime_error);
  EXPECT_NO_THROW(Simulation::load_snapshot(good));
  for (const auto& f : {text, good, cut}) fs::remove(f);
}

TEST(SolverSnapshot, LeavesNothingBehindWhenItCannotWrite) {
  Simulation sim = testing::shaking_pile(5e-4);
  const fs::path not_a_dir = scratch("plain_file");
  std::ofstream(not_a_dir) << "x";
  const fs::path file = not_a_dir / "x.h5";
  EXPECT_ANY_THROW(sim.save_snapshot(file));
  EXPECT_FALSE(fs::exists(file));
  for (const auto& e : fs::directory_iterator(scratch("")))
    EXPECT_EQ(e.path().filename().string().find("tmp"), std::string::npos) << e.path();
  fs::remove(not_a_dir);
}

}  // namespace
}  // namespace ballast::dem
