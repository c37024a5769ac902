#pragma once
// Turns one delimited text file, described by a manifest entry, into a results-schema recording in
// SI units. Four position sensors give vertical_path as their mean and plate_tilt as the angle of
// the plane fitted through them.
#include <array>

#include "ballast/data/manifest.h"
#include "ballast/data/text_table.h"
#include "ballast/recording.h"

namespace ballast::data {

// Throws ParseError (file, line, column) for a missing column, a unit that is unknown or disagrees
// with the manifest, time that does not increase, or a surrogate flag that contradicts the manifest.
Recording to_recording(const TextTable& table, const ManifestFile& entry, const Manifest& manifest);
Recording parse_recording(const ManifestFile& entry, const Manifest& manifest);  // reads root / entry.path

struct PlaneFit {
  double mean = 0;  // m, the mean of the four readings
  double tilt = 0;  // rad, angle between the fitted plane and the horizontal
};
// Least-squares plane z = a + b x + c y through four readings at the given (x, y) positions.
class SensorPlane {
 public:
  explicit SensorPlane(const std::array<std::array<double, 2>, 4>& positions);  // DataError if collinear
  PlaneFit fit(const std::array<double, 4>& z) const;

 private:
  std::array<std::array<double, 4>, 2> slope_weights_{};  // rows give b and c from z
};

}  // namespace ballast::data
