#include "ballast/analysis/dtw.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/series_checks.h"

// The sweep is compiled twice on x86-64 with GCC and picked at run time: AVX2 doubles the width of
// the vectorised inner loop without tying the binary to the machine it was built on.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define BALLAST_DTW_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define BALLAST_DTW_CLONES
#endif

namespace ballast::analysis {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

enum Step : std::uint8_t { from_x = 0, from_y = 1, from_both = 2 };

// The window's cells on anti-diagonal k = i + j are the rows first..last (first == last + 1 when
// the diagonal has none, as between the cells of a zero-radius band).
struct Diagonal {
  std::size_t first = 0, last = 0;
  std::size_t count() const { return last + 1 - first; }
};

std::vector<Diagonal> diagonals_of(const WarpingWindow& w) {
  const std::size_t n = w.rows(), m = w.columns;
  std::vector<Diagonal> out(n + m - 1);
  std::size_t first = 0, last = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    while (first + w.hi[first] < k) ++first;
    while (last + 1 < n && last + 1 + w.lo[last + 1] <= k) ++last;
    out[k] = {first, last};
  }
  return out;
}

// Step decisions at 2 bits per cell; each diagonal starts on a byte so that packing needs no
// read-modify-write.
class StepStore {
 public:
  explicit StepStore(const std::vector<Diagonal>& diagonals) : offset_(diagonals.size()) {
    std::size_t bytes = 0;
    for (std::size_t k = 0; k < diagonals.size(); ++k) {
      offset_[k] = bytes;
      bytes += (diagonals[k].count() + 3) / 4;
    }
    bits_ = std::make_unique_for_overwrite<std::uint8_t[]>(bytes + 1);
  }
  void store(std::size_t k, const std::int64_t* steps, std::size_t count) {
    std::uint8_t* out = bits_.get() + offset_[k];
    for (std::size_t q = 0; q < count / 4; ++q, steps += 4)
      out[q] = static_cast<std::uint8_t>(steps[0] | steps[1] << 2 | steps[2] << 4 | steps[3] << 6);
    std::uint8_t tail = 0;
    for (std::size_t r = 0; r < count % 4; ++r) tail |= static_cast<std::uint8_t>(steps[r] << (2 * r));
    if (count % 4 != 0) out[count / 4] = tail;
  }
  Step at(std::size_t k, std::size_t position) const {
    return static_cast<Step>((bits_[offset_[k] + position / 4] >> (2 * (position % 4))) & 3);
  }

 private:
  std::vector<std::size_t> offset_;
  std::unique_ptr<std::uint8_t[]> bits_;
};

template <LocalCost C>
inline double local_cost(double a, double b) {
  const double d = a - b;
  if constexpr (C == LocalCost::absolute)
    return std::fabs(d);
  else
    return d * d;
}

// One sweep over the anti-diagonals; returns D(n-1, m-1). Three rotating buffers hold diagonals
// k-2, k-1 and k indexed by row + 1; every diagonal writes infinity just outside its own rows,
// which is the only place the next two diagonals can read beyond it.
template <LocalCost C, bool KeepSteps>
BALLAST_DTW_CLONES double sweep(const double* x, std::size_t n, const double* y_reversed, std::size_t m,
                                const std::vector<Diagonal>& diagonals, double diagonal_weight,
                                StepStore* steps) {
  std::vector<double> buffers(3 * (n + 2), inf);
  double* before = buffers.data();
  double* previous = before + (n + 2);
  double* current = previous + (n + 2);
  std::vector<std::int64_t> decisions(KeepSteps ? n + 1 : 0, from_x);

  current[1] = local_cost<C>(x[0], y_reversed[m - 1]);
  if constexpr (KeepSteps) steps->store(0, decisions.data(), 1);
  for (std::size_t k = 1; k < diagonals.size(); ++k) {
    std::swap(before, previous);
    std::swap(previous, current);
    const Diagonal diagonal = diagonals[k];
    const std::size_t first = diagonal.first, count = diagonal.count();
    const double* __restrict xs = x + first;
    const double* __restrict ys = y_reversed + (m - 1 - k + first);  // y[k - i] for i = first, ...
    const double* __restrict up = previous + first;                 // D(i-1, j)
    const double* __restrict left = previous + first + 1;           // D(i, j-1)
    const double* __restrict diag = before + first;                 // D(i-1, j-1)
    double* __restrict out = current + first + 1;
    if constexpr (KeepSteps) {
      std::int64_t* __restrict decided = decisions.data();
      for (std::size_t t = 0; t < count; ++t) {
        const double d = local_cost<C>(xs[t], ys[t]);
        const double via_x = up[t] + d, via_y = left[t] + d, via_both = diag[t] + diagonal_weight * d;
        const double best_single = std::min(via_x, via_y);  // via_x on a tie, as in fastdtw
        const std::int64_t single = via_y < via_x;
        const std::int64_t both = via_both < best_single;
        out[t] = std::min(best_single, via_both);
        decided[t] = single + both * (from_both - single);
      }
      steps->store(k, decided, count);
    } else {
      for (std::size_t t = 0; t < count; ++t) {
        const double d = local_cost<C>(xs[t], ys[t]);
        out[t] = std::min(std::min(up[t], left[t]) + d, diag[t] + diagonal_weight * d);
      }
    }
    current[first] = inf;
    current[diagonal.last + 2] = inf;
  }
  return current[n];
}

void check_inputs(std::span<const double> x, std::span<const double> y, const WarpingWindow& w) {
  require_series(x, "DTW series x");
  require_series(y, "DTW series y");
  if (w.rows() != x.size() || w.columns != y.size())
    throw AnalysisError("warping window is " + std::to_string(w.rows()) + " x " + std::to_string(w.columns) +
                        " but the series have " + std::to_string(x.size()) + " and " +
                        std::to_string(y.size()) + " samples");
  require_path_exists(w);
}

template <bool KeepSteps>
double run_sweep(std::span<const double> x, std::span<const double> y, const std::vector<Diagonal>& diagonals,
                 const DtwOptions& options, StepStore* steps) {
  const std::vector<double> y_reversed(y.rbegin(), y.rend());
  const double weight = options.step == StepPattern::symmetric2 ? 2.0 : 1.0;
  const double distance =
      options.cost == LocalCost::absolute
          ? sweep<LocalCost::absolute, KeepSteps>(x.data(), x.size(), y_reversed.data(), y.size(), diagonals,
                                                  weight, steps)
          : sweep<LocalCost::squared, KeepSteps>(x.data(), x.size(), y_reversed.data(), y.size(), diagonals,
                                                 weight, steps);
  if (!std::isfinite(distance))
    throw AnalysisError("DTW accumulated cost overflowed (" + std::to_string(distance) +
                        "); rescale the series");
  return distance;
}

WarpingPath backtrack(const StepStore& steps, const std::vector<Diagonal>& diagonals, std::size_t n,
                      std::size_t m) {
  WarpingPath path;
  path.reserve(n + m);
  std::size_t i = n - 1, j = m - 1;
  while (i != 0 || j != 0) {
    path.push_back({i, j});
    const std::size_t k = i + j;
    switch (steps.at(k, i - diagonals[k].first)) {
      case from_x: --i; break;
      case from_y: --j; break;
      default: --i, --j; break;
    }
  }
  path.push_back({0, 0});
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

DtwResult dtw(std::span<const double> x, std::span<const double> y, const WarpingWindow& window,
              const DtwOptions& options) {
  check_inputs(x, y, window);
  const std::vector<Diagonal> diagonals = diagonals_of(window);
  StepStore steps(diagonals);
  DtwResult result;
  result.distance = run_sweep<true>(x, y, diagonals, options, &steps);
  result.path = backtrack(steps, diagonals, x.size(), y.size());
  return result;
}

DtwResult dtw(std::span<const double> x, std::span<const double> y, const DtwOptions& options) {
  require_series(x, "DTW series x");
  require_series(y, "DTW series y");
  return dtw(x, y, full_window(x.size(), y.size()), options);
}

double dtw_distance(std::span<const double> x, std::span<const double> y, const WarpingWindow& window,
                    const DtwOptions& options) {
  check_inputs(x, y, window);
  return run_sweep<false>(x, y, diagonals_of(window), options, nullptr);
}

double dtw_distance(std::span<const double> x, std::span<const double> y, const DtwOptions& options) {
  require_series(x, "DTW series x");
  require_series(y, "DTW series y");
  return dtw_distance(x, y, full_window(x.size(), y.size()), options);
}

}  // namespace ballast::analysis
