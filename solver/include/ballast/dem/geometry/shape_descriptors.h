#pragma once
// Shape numbers a DEM user compares against scanned ballast.
#include "ballast/dem/geometry/clump_template.h"

namespace ballast::dem {

struct ShapeDescriptors {
  // m, the clump's extents along its principal axes of inertia, sorted long >= intermediate >= short.
  double long_extent = 0, intermediate_extent = 0, short_extent = 0;
  double elongation = 0;  // intermediate / long (Zingg ratios, as in Blott & Pye 2008)
  double flatness = 0;    // short / intermediate
  // The convex hull of points sampled on the surface: the envelope a stone scanner or a sieve sees,
  // without the cusps where a clump's spheres meet.
  double hull_volume = 0;  // m3
  double hull_area = 0;    // m2
  double sphericity = 0;   // Wadell: area of the sphere of the hull's volume / the hull's area
};

// points_per_sphere sets the sampling; the hull's area and volume converge from below as 1/points.
ShapeDescriptors describe_shape(const ClumpTemplate& clump, int points_per_sphere = 4000);

}  // namespace ballast::dem
