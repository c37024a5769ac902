#include "ballast/dem/geometry/shape_descriptors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

namespace ballast::dem {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// Fibonacci lattice: nearly uniform points without the pole clustering of a latitude grid.
void sample_sphere(const Eigen::Vector3d& centre, double radius, int n, std::vector<Point>& out) {
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n;
    const double rho = std::sqrt(1.0 - z * z);
    const double phi = golden_angle * k;
    out.emplace_back(centre.x() + radius * rho * std::cos(phi), centre.y() + radius * rho * std::sin(phi),
                     centre.z() + radius * z);
  }
}

// The body axes are the principal axes, so an extent is a span of one coordinate over the balls.
std::array<double, 3> principal_extents(const ClumpTemplate& clump) {
  std::array<double, 3> extents{};
  for (int k = 0; k < 3; ++k) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < clump.radii.size(); ++i) {
      lo = std::min(lo, clump.centres[i][k] - clump.radii[i]);
      hi = std::max(hi, clump.centres[i][k] + clump.radii[i]);
    }
    extents[k] = hi - lo;
  }
  std::sort(extents.begin(), extents.end(), std::greater<>());
  return extents;
}

}  // namespace

ShapeDescriptors describe_shape(const ClumpTemplate& clump, int points_per_sphere) {
  ShapeDescriptors d;
  const auto extents = principal_extents(clump);
  d.long_extent = extents[0];
  d.intermediate_extent = extents[1];
  d.short_extent = extents[2];
  d.elongation = d.intermediate_extent / d.long_extent;
  d.flatness = d.short_extent / d.intermediate_extent;

  std::vector<Point> points;
  points.reserve(clump.radii.size() * static_cast<std::size_t>(points_per_sphere));
  for (std::size_t i = 0; i < clump.radii.size(); ++i)
    sample_sphere(clump.centres[i], clump.radii[i], points_per_sphere, points);
  Mesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  d.hull_volume = CGAL::Polygon_mesh_processing::volume(hull);
  d.hull_area = CGAL::Polygon_mesh_processing::area(hull);
  d.sphericity = std::cbrt(std::numbers::pi) * std::pow(6.0 * d.hull_volume, 2.0 / 3.0) / d.hull_area;
  return d;
}

}  // namespace ballast::dem
