#include "ballast/dem/contact/pair_table.h"

#include <bit>

namespace ballast::dem {

std::uint64_t PairTable::hash_of(const PairKey& k) {
  std::uint64_t h = std::bit_cast<std::uint64_t>(k.r0);
  h ^= (std::uint64_t{k.material1} << 40) ^ (std::uint64_t{k.material2} << 20);
  return h * 0x9E3779B97F4A7C15ull;
}

std::uint32_t PairTable::type(std::uint32_t material1, std::uint32_t material2, double r0,
                              std::span<const Material> materials, const CombineFn& combine) {
  const PairKey key{material1, material2, r0};
  const std::uint64_t h = hash_of(key);
  auto [begin, end] = index_.equal_range(h);
  for (auto it = begin; it != end; ++it) {
    const PairKey& k = keys_[it->second];
    if (k.material1 == material1 && k.material2 == material2 && k.r0 == r0) return it->second;
  }
  const auto id = static_cast<std::uint32_t>(keys_.size());
  keys_.push_back(key);
  constants_.push_back(combine(materials[material1], materials[material2], r0));
  index_.emplace(h, id);
  return id;
}

void PairTable::recombine(std::span<const Material> materials, const CombineFn& combine) {
  for (std::size_t i = 0; i < keys_.size(); ++i)
    constants_[i] = combine(materials[keys_[i].material1], materials[keys_[i].material2], keys_[i].r0);
}

void PairTable::clear() {
  keys_.clear();
  constants_.clear();
  index_.clear();
}

}  // namespace ballast::dem
