#pragma once
// Deterministic random numbers for the surrogate: std::mt19937_64's sequence is fixed by the C++
// standard, and the distributions below are written out (the standard library's are not portable),
// so a seed gives the same recordings with any conforming compiler.
#include <cstdint>
#include <random>
#include <string_view>
#include <vector>

namespace ballast::data {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform();                       // [0, 1)
  double uniform(double lo, double hi);   // [lo, hi)
  double normal();                        // mean 0, standard deviation 1
  double normal(double mean, double sd) { return mean + sd * normal(); }
  std::size_t index(std::size_t n);       // uniform in [0, n)
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[index(i)]);
  }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

// An independent stream for each labelled part, so that one test's recording does not change when
// another's construction does.
std::uint64_t derive_seed(std::uint64_t seed, std::string_view label);

}  // namespace ballast::data
