#include <gtest/gtest.h>
#include <hdf5.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "ballast/recording.h"

namespace fs = std::filesystem;

namespace {

ballast::Recording sample() {
  ballast::Recording r;
  r.meta.source = ballast::Source::surrogate;
  r.meta.ballast = "kieselkalk";
  r.meta.test_kind = ballast::TestKind::shear;
  r.meta.normal_load = 20e3;
  r.meta.repeat = 2;
  r.meta.seed = 0xFFFFFFFFFFFFFFF1ull;  // exercises the full 64-bit range
  r.meta.parameters = {{"young", 3e10}, {"law", "cdm"}};
  r.meta.code_version = "abc123-dirty";
  r.meta.note = "surrogate: constructed, not measured";
  // Values that a decimal round trip would not preserve.
  r.set(ballast::channel::time, "s", {0.0, 2.0, 4.0, 1.0 / 3.0});
  r.set(ballast::channel::shear_force, "N", {0.1, -0.0, 1e-300, std::nextafter(1.0, 2.0)});
  r.set("custom_temperature", "K", {293.15, 293.2, 293.25, 293.3});
  return r;
}

TEST(Recording, Hdf5RoundTripIsBitwise) {
  const fs::path p = "roundtrip.h5";
  const ballast::Recording r = sample();
  ballast::write_hdf5(r, p);
  const ballast::Recording back = ballast::read_hdf5(p);
  EXPECT_EQ(back.meta, r.meta);
  ASSERT_EQ(back.channels().size(), 3u);
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(back.channels()[c].name, r.channels()[c].name);  // order preserved
    EXPECT_EQ(back.channels()[c].unit, r.channels()[c].unit);
    ASSERT_EQ(back.channels()[c].values.size(), 4u);
    EXPECT_EQ(std::memcmp(back.channels()[c].values.data(), r.channels()[c].values.data(), 4 * sizeof(double)), 0);
  }
  EXPECT_FALSE(fs::exists("roundtrip.h5.tmp." + std::to_string(::getpid())));
}

TEST(Recording, EqualRecordingsGiveEqualBytes) {
  // Written a second apart: without HDF5's object time stamps the files are identical, so a job that
  // reruns and writes the same recording lets the task runner skip its dependants.
  ballast::write_hdf5(sample(), "bytes_a.h5");
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  ballast::write_hdf5(sample(), "bytes_b.h5");
  const auto read = [](const char* p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(read("bytes_a.h5"), read("bytes_b.h5"));
}

TEST(Recording, SchemaChannelsNeedTheirSIUnit) {
  ballast::Recording r;
  EXPECT_THROW(r.set(ballast::channel::normal_force, "kN", {1.0}), ballast::SchemaError);
  EXPECT_EQ(ballast::expected_unit(ballast::channel::vertical_path), "m");
}

TEST(Recording, ChannelsMustHaveEqualLength) {
  ballast::Recording r;
  r.set(ballast::channel::time, "s", {0, 1, 2});
  EXPECT_THROW(r.set(ballast::channel::normal_force, "N", {0, 1}), ballast::SchemaError);
  EXPECT_THROW(r.channel("porosity"), ballast::SchemaError);
}

TEST(Recording, CsvExport) {
  const fs::path p = "export.csv";
  ballast::write_csv(sample(), p);
  std::ifstream in(p);
  std::string line, header;
  std::vector<std::string> meta, rows;
  while (std::getline(in, line)) {
    if (line.starts_with("#")) meta.push_back(line);
    else if (header.empty()) header = line;
    else rows.push_back(line);
  }
  EXPECT_EQ(header, "time [s],shear_force [N],custom_temperature [K]");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NE(std::find(meta.begin(), meta.end(), "# source: surrogate"), meta.end());
  // 17 significant digits read back to the same double.
  std::istringstream row(rows[3]);
  std::string cell;
  std::getline(row, cell, ',');
  EXPECT_EQ(std::stod(cell), 1.0 / 3.0);
}

TEST(Recording, TruncatedFileIsAClearError) {
  ballast::write_hdf5(sample(), "full.h5");
  const auto size = fs::file_size("full.h5");
  fs::copy_file("full.h5", "truncated.h5", fs::copy_options::overwrite_existing);
  fs::resize_file("truncated.h5", size / 2);
  try {
    ballast::read_hdf5("truncated.h5");
    FAIL();
  } catch (const ballast::SchemaError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated.h5"), std::string::npos) << e.what();
  }
}

TEST(Recording, ForeignFilesAreClearErrors) {
  std::ofstream("text.h5") << "time,force\n0,1\n";
  EXPECT_THROW(ballast::read_hdf5("text.h5"), ballast::SchemaError);
  EXPECT_THROW(ballast::read_hdf5("does-not-exist.h5"), ballast::SchemaError);
  // A valid HDF5 file that is not a recording.
  hid_t f = H5Fcreate("foreign.h5", H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t g = H5Gcreate2(f, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(g);
  H5Fclose(f);
  try {
    ballast::read_hdf5("foreign.h5");
    FAIL();
  } catch (const ballast::SchemaError& e) {
    EXPECT_NE(std::string(e.what()).find("not a ballast recording"), std::string::npos) << e.what();
  }
}

}  // namespace
