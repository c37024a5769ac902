#pragma once
// Synthetic compression programmes with exactly known characteristics, for the tests.
#include <cstddef>
#include <vector>

namespace ballast::analysis::testing {

struct Programme {
  std::vector<double> time, force, path;
};

// Four cycles over the levels 10..30 kN (1 kN per sample on ramps, unloading to 1 kN), with
// path = force / stiffness + cycle * settlement, so that B = stiffness, each increment between
// cycles is `settlement` and the initial path is 0.98 * 30 kN / stiffness, exactly. The
// settlement step comes with the first force step of a cycle: a path jump at constant force would
// make two points of the curve indistinguishable by force, and so by DTW.
// hold(cycle, level) gives how many extra samples the programme stays at each level: different
// hold timings of one and the same force-path curve.
template <class Hold>
Programme compression_programme(double stiffness, double settlement, Hold hold) {
  const double levels[] = {10e3, 15e3, 20e3, 25e3, 30e3};
  Programme p;
  double f = 0;
  auto emit = [&](int cycle) {
    p.time.push_back(2.0 * static_cast<double>(p.time.size()));  // 0.5 Hz
    p.force.push_back(f);
    p.path.push_back(f / stiffness + cycle * settlement);
  };
  emit(0);
  for (int cycle = 0; cycle < 4; ++cycle) {
    for (int l = 0; l < 5; ++l) {
      while (f < levels[l]) {
        f += 1e3;
        emit(cycle);
      }
      for (std::size_t h = 0; h < hold(cycle, l); ++h) emit(cycle);
    }
    while (f > 1e3) {
      f -= 1e3;
      emit(cycle);
    }
  }
  return p;
}

}  // namespace ballast::analysis::testing
