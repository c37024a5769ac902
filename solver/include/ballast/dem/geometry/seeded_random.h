#pragma once
// Random numbers that are the same on every platform for a given seed: the standard fixes
// mt19937_64's sequence but not the output of its distributions, so the conversions live here.
#include <cstdint>
#include <random>

#include <Eigen/Geometry>

namespace ballast::dem {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Uniform in {0, ..., n-1}; the modulo bias is below 2^-40 for any n a specimen uses.
  std::uint64_t below(std::uint64_t n) { return engine_() % n; }

  // Uniform on SO(3) (Shoemake 1992, "Uniform random rotations", Graphics Gems III).
  Eigen::Quaterniond orientation();

 private:
  std::mt19937_64 engine_;
};

}  // namespace ballast::dem
