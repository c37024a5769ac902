#include "enclosing_sphere.h"

#include <CGAL/Cartesian.h>
#include <CGAL/Min_sphere_of_spheres_d.h>
#include <CGAL/Min_sphere_of_spheres_d_traits_3.h>

namespace ballast::dem {
namespace {
using Kernel = CGAL::Cartesian<double>;
// Square roots in double: the result feeds a spacing with its own safety margin, not a predicate.
using Traits = CGAL::Min_sphere_of_spheres_d_traits_3<Kernel, double, CGAL::Tag_true>;
using MinSphere = CGAL::Min_sphere_of_spheres_d<Traits>;
}  // namespace

EnclosingSphere minimal_enclosing_sphere(std::span<const Eigen::Vector3d> centres,
                                         std::span<const double> radii) {
  std::vector<Traits::Sphere> spheres;
  spheres.reserve(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i)
    spheres.emplace_back(Kernel::Point_3(centres[i].x(), centres[i].y(), centres[i].z()), radii[i]);
  MinSphere ms(spheres.begin(), spheres.end());  // CGAL computes lazily, so not const
  EnclosingSphere result;
  auto c = ms.center_cartesian_begin();
  for (int k = 0; k < 3; ++k, ++c) result.centre[k] = *c;
  result.radius = ms.radius();
  return result;
}

}  // namespace ballast::dem
