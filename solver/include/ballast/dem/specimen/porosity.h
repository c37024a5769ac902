#pragma once

namespace ballast::dem {

// 1 - solid / (length x width x height): the paper's porosity from the plate height (Sect. 3.3),
// with the solid volume the sum of the clumps' spheres. Throws std::invalid_argument for a
// non-positive size or a solid volume that does not fit.
double porosity(double solid_volume, double length, double width, double height);

// m, the plate height at which a specimen of that solid volume has the given porosity.
double height_at_porosity(double solid_volume, double length, double width, double porosity);

}  // namespace ballast::dem
