#pragma once
// Pair constants depend only on the two materials and the equivalent radius, so contacts share
// them through a small table instead of each carrying its own copy: the contact loop then streams
// a 4-byte index per pair, and a changed material (settling friction) reaches every contact at once.
#include <cstdint>
#include <functional>
#include <span>
#include <unordered_map>
#include <vector>

#include "ballast/config.h"
#include "ballast/dem/contact_law.h"

namespace ballast::dem {

using CombineFn = std::function<PairConstants(const Material&, const Material&, double r0)>;

struct PairKey {
  std::uint32_t material1, material2;
  double r0;  // m, equivalent radius
};

class PairTable {
 public:
  // Index of the constants for (material of body 1, material of body 2, r0); combined on first use.
  std::uint32_t type(std::uint32_t material1, std::uint32_t material2, double r0,
                     std::span<const Material> materials, const CombineFn& combine);
  // Combines every entry again (after a material changed).
  void recombine(std::span<const Material> materials, const CombineFn& combine);
  std::span<const PairConstants> constants() const { return constants_; }
  std::span<const PairKey> keys() const { return keys_; }  // in index order
  void clear();

 private:
  static std::uint64_t hash_of(const PairKey& k);
  std::vector<PairKey> keys_;
  std::vector<PairConstants> constants_;
  std::unordered_multimap<std::uint64_t, std::uint32_t> index_;
};

// YADE's equivalent radii: R1 R2/(R1 + R2) for two spheres; a wall counts as a sphere of
// 1e8 times the sphere's radius (Ig2_Wall_Sphere_ScGeom with hertzian=True, hertzFac = 1e8).
inline constexpr double hertzian_wall_factor = 1e8;
inline double sphere_pair_radius(double r1, double r2) { return r1 * r2 / (r1 + r2); }
inline double wall_pair_radius(double r) {
  const double wall = hertzian_wall_factor * r;
  return wall * r / (wall + r);
}

}  // namespace ballast::dem
