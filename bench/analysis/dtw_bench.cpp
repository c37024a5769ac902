// DTW speed: exact (with path and distance only), Sakoe-Chiba bands and FastDTW on two series of
// 2,000 and of 20,000 samples, side by side with the ratio to exact DTW with path. The target
// (issue 9) is exact 2,000 x 2,000 with path under 5 ms on one core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "ballast/analysis/dtw.h"

namespace {

using namespace ballast::analysis;

// Two load-controlled-looking signals whose plateaus are reached at different times.
std::vector<double> signal(std::size_t n, double shift) {
  std::vector<double> s(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n);
    s[k] = std::round(5 * std::sin(3.1 * (t + shift)) * std::sin(3.1 * (t + shift))) + 0.01 * std::sin(97.0 * t);
  }
  return s;
}

struct Pair {
  std::vector<double> x, y;
};
const Pair& pair_of(std::size_t n) {
  static std::map<std::size_t, Pair> cache;
  auto [it, fresh] = cache.try_emplace(n);
  if (fresh) it->second = {signal(n, 0.0), signal(n, 0.02)};
  return it->second;
}

void exact_path(benchmark::State& s) {
  const Pair& p = pair_of(s.range(0));
  for (auto _ : s) benchmark::DoNotOptimize(dtw(p.x, p.y).distance);
}
void exact_distance(benchmark::State& s) {
  const Pair& p = pair_of(s.range(0));
  for (auto _ : s) benchmark::DoNotOptimize(dtw_distance(p.x, p.y));
}
void band_path(benchmark::State& s) {  // range(1): radius as a percentage of the length
  const Pair& p = pair_of(s.range(0));
  const WarpingWindow w = sakoe_chiba_window(p.x.size(), p.y.size(), p.x.size() * s.range(1) / 100);
  for (auto _ : s) benchmark::DoNotOptimize(dtw(p.x, p.y, w).distance);
}
void fast_path(benchmark::State& s) {  // range(1): FastDTW radius
  const Pair& p = pair_of(s.range(0));
  for (auto _ : s) benchmark::DoNotOptimize(fastdtw(p.x, p.y, s.range(1)).distance);
}

BENCHMARK(exact_path)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(exact_distance)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(band_path)->Args({2000, 10})->Args({2000, 1})->Args({20000, 10})->Args({20000, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(fast_path)->Args({2000, 1})->Args({2000, 10})->Args({20000, 1})->Args({20000, 10})->Unit(benchmark::kMillisecond);

// Collects each run's CPU time per iteration so that the table can compare them: on a shared
// machine the CPU time of this single-threaded code is its time on one core, without preemption.
class Collector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ms;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration) ms[r.benchmark_name()] = r.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

double lookup(const Collector& c, const std::string& name) {
  const auto it = c.ms.find(name);
  return it == c.ms.end() ? NAN : it->second;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  for (const int n : {2000, 20000}) {
    const std::string suffix = std::string("/").append(std::to_string(n));
    const double base = lookup(collector, "exact_path" + suffix);
    std::printf("\n%d x %d samples        CPU time [ms]   ratio to exact with path\n", n, n);
    const std::pair<const char*, std::string> rows[] = {
        {"exact, with path", "exact_path" + suffix},
        {"exact, distance only", "exact_distance" + suffix},
        {"band 10% of length", "band_path" + suffix + "/10"},
        {"band 1% of length", "band_path" + suffix + "/1"},
        {"FastDTW radius 1", "fast_path" + suffix + "/1"},
        {"FastDTW radius 10", "fast_path" + suffix + "/10"}};
    for (const auto& [label, name] : rows) {
      const double t = lookup(collector, name);
      std::printf("  %-24s %10.3f   %8.3f\n", label, t, t / base);
    }
  }
  if (const double t = lookup(collector, "exact_path/2000"); t == t)
    std::printf("\nexact 2000 x 2000 with path: %.3f ms (target < 5 ms): %s\n", t, t < 5 ? "met" : "NOT met");
  benchmark::Shutdown();
}
