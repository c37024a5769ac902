#include "ballast/analysis/alignment.h"

#include <numeric>

#include "ballast/analysis/error.h"

namespace ballast::analysis {

std::string to_string(AlignmentMethod::Search s) {
  switch (s) {
    case AlignmentMethod::Search::exact: return "exact";
    case AlignmentMethod::Search::band: return "band";
    case AlignmentMethod::Search::fast: return "fast";
  }
  return "?";
}

AlignmentMethod::Search search_from_string(const std::string& s) {
  if (s == "exact") return AlignmentMethod::Search::exact;
  if (s == "band") return AlignmentMethod::Search::band;
  if (s == "fast") return AlignmentMethod::Search::fast;
  throw AnalysisError("unknown DTW search '" + s + "' (expected exact, band or fast)");
}

DtwResult align(std::span<const double> series, std::span<const double> reference, const AlignmentMethod& method) {
  switch (method.search) {
    case AlignmentMethod::Search::exact: return dtw(series, reference, method.dtw);
    case AlignmentMethod::Search::band:
      return dtw(series, reference, sakoe_chiba_window(series.size(), reference.size(), method.radius), method.dtw);
    case AlignmentMethod::Search::fast: return fastdtw(series, reference, method.radius, method.dtw);
  }
  throw AnalysisError("unknown DTW search");
}

ReferenceMap reference_map(const WarpingPath& path, std::size_t reference_length) {
  if (path.empty() || path.back().j + 1 != reference_length)
    throw AnalysisError("warping path does not end at the reference's last sample " +
                        std::to_string(reference_length == 0 ? 0 : reference_length - 1));
  ReferenceMap map{std::vector<std::size_t>(reference_length), std::vector<std::size_t>(reference_length)};
  std::size_t expected_j = 0;
  for (const PathPoint& p : path) {
    if (p.j == expected_j) {
      map.first[p.j] = p.i;
      ++expected_j;
    } else if (p.j + 1 != expected_j) {
      throw AnalysisError("warping path skips or revisits reference sample " + std::to_string(p.j));
    }
    map.last[p.j] = p.i;
  }
  return map;
}

std::string to_string(RunValue v) {
  switch (v) {
    case RunValue::first: return "first";
    case RunValue::last: return "last";
    case RunValue::mean: return "mean";
  }
  return "?";
}

RunValue run_value_from_string(const std::string& s) {
  if (s == "first") return RunValue::first;
  if (s == "last") return RunValue::last;
  if (s == "mean") return RunValue::mean;
  throw AnalysisError("unknown run value '" + s + "' (expected first, last or mean)");
}

std::vector<double> warp_to_reference(std::span<const double> values, const ReferenceMap& map, RunValue how) {
  std::vector<double> out(map.size());
  for (std::size_t j = 0; j < map.size(); ++j) {
    const std::size_t a = map.first[j], b = map.last[j];
    if (b >= values.size() || a > b)
      throw AnalysisError("index map points to sample " + std::to_string(b) + " of a series with " +
                          std::to_string(values.size()) + " samples");
    switch (how) {
      case RunValue::first: out[j] = values[a]; break;
      case RunValue::last: out[j] = values[b]; break;
      case RunValue::mean:
        out[j] = std::accumulate(values.begin() + a, values.begin() + b + 1, 0.0) / static_cast<double>(b - a + 1);
        break;
    }
  }
  return out;
}

}  // namespace ballast::analysis
