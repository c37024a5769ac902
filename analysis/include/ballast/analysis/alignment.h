#pragma once
// Aligning one series to a reference and carrying the alignment to other channels: the
// "index rearrangement" of the paper's Sect. 2.1. Diagnosis code reuses these for residuals.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "ballast/analysis/dtw.h"

namespace ballast::analysis {

struct AlignmentMethod {
  enum class Search { exact, band, fast };
  // FastDTW with radius 1 is the python `fastdtw` package's default, which the paper probably used.
  Search search = Search::fast;
  std::size_t radius = 1;  // band half-width or FastDTW radius, in samples
  DtwOptions dtw;
};

std::string to_string(AlignmentMethod::Search s);
AlignmentMethod::Search search_from_string(const std::string& s);  // exact | band | fast

// Warping path between `series` (path.i) and `reference` (path.j).
DtwResult align(std::span<const double> series, std::span<const double> reference, const AlignmentMethod& method);

// For each reference sample j, the run first[j]..last[j] of series samples the path matches to it
// (a monotone path matches every reference sample to a contiguous, non-empty run).
struct ReferenceMap {
  std::vector<std::size_t> first, last;
  std::size_t size() const { return first.size(); }
};
ReferenceMap reference_map(const WarpingPath& path, std::size_t reference_length);

// Which value of a matched run stands for the reference sample. `mean` does not depend on which
// end of a run the tie-breaking lands on; `first` and `last` keep single measured samples.
enum class RunValue { first, last, mean };
std::string to_string(RunValue v);
RunValue run_value_from_string(const std::string& s);  // first | last | mean

// `values` (a channel of the aligned series) on the reference's samples. Throws when the map
// points beyond `values`.
std::vector<double> warp_to_reference(std::span<const double> values, const ReferenceMap& map, RunValue how);

}  // namespace ballast::analysis
