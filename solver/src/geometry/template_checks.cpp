#include "template_checks.h"

#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include <CGAL/Exact_rational.h>

namespace ballast::dem {
namespace {

using Exact = CGAL::Exact_rational;

std::string describe(std::span<const Sphere> spheres, std::size_t i) {
  const Sphere& s = spheres[i];
  std::ostringstream out;
  out.precision(6);
  out << "sphere [" << i << "] (r " << s.radius * 1e3 << " mm at (" << s.centre[0] * 1e3 << ", "
      << s.centre[1] * 1e3 << ", " << s.centre[2] * 1e3 << ") mm)";
  return out.str();
}

std::string mm(double metres) {
  std::ostringstream out;
  out.precision(6);
  out << metres * 1e3 << " mm";
  return out.str();
}

// Every double is a rational, so the squared distance and the squared bounds compare without rounding.
Exact squared_distance(const Sphere& a, const Sphere& b) {
  Exact sum = 0;
  for (int k = 0; k < 3; ++k) {
    const Exact d = Exact(b.centre[k]) - Exact(a.centre[k]);
    sum += d * d;
  }
  return sum;
}

double distance(const Sphere& a, const Sphere& b) {
  return std::hypot(b.centre[0] - a.centre[0], b.centre[1] - a.centre[1], b.centre[2] - a.centre[2]);
}

// d >= r_a + r_b - tol, exactly (a negative bound is always met).
bool overlap_within_tolerance(const Sphere& a, const Sphere& b, double tol) {
  const Exact bound = Exact(a.radius) + Exact(b.radius) - Exact(tol);
  return bound <= 0 || squared_distance(a, b) >= bound * bound;
}

// d <= r_a + r_b + tol, exactly.
bool touching(const Sphere& a, const Sphere& b, double tol) {
  const Exact bound = Exact(a.radius) + Exact(b.radius) + Exact(tol);
  return squared_distance(a, b) <= bound * bound;
}

void check_values(std::span<const Sphere> spheres, const TemplateChecks& checks) {
  if (spheres.empty()) throw TemplateError("clump template: a clump needs at least one sphere");
  if (!(checks.touch_tolerance >= 0) || !std::isfinite(checks.touch_tolerance))
    throw TemplateError("clump template: touch tolerance must be a finite length >= 0");
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Sphere& s = spheres[i];
    const bool finite = std::isfinite(s.centre[0]) && std::isfinite(s.centre[1]) &&
                        std::isfinite(s.centre[2]) && std::isfinite(s.radius);
    if (!finite || s.radius <= 0)
      throw TemplateError("clump template: " + describe(spheres, i) +
                          " needs a finite centre and a radius > 0");
  }
}

void check_overlaps(std::span<const Sphere> spheres, double tol) {
  std::string problems;
  for (std::size_t i = 0; i < spheres.size(); ++i)
    for (std::size_t j = i + 1; j < spheres.size(); ++j) {
      if (overlap_within_tolerance(spheres[i], spheres[j], tol)) continue;
      const double overlap = spheres[i].radius + spheres[j].radius - distance(spheres[i], spheres[j]);
      problems += (problems.empty() ? "" : "; ") + describe(spheres, i) + " and " +
                  describe(spheres, j) + " overlap by " + mm(overlap);
    }
  if (!problems.empty())
    throw TemplateError("clump template: " + problems + " (allowed: " + mm(tol) +
                        "; the clump volume is the sum of its spheres only if they do not overlap)");
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// A sphere that touches nothing would be held in place by no physical contact: reject the template,
// naming the sphere outside the body of sphere [0] that comes closest to it.
void check_connected(std::span<const Sphere> spheres, double tol) {
  std::vector<std::size_t> parent(spheres.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t i = 0; i < spheres.size(); ++i)
    for (std::size_t j = i + 1; j < spheres.size(); ++j)
      if (touching(spheres[i], spheres[j], tol)) parent[find_root(parent, i)] = find_root(parent, j);

  const std::size_t body = find_root(parent, 0);
  double best_gap = INFINITY;
  std::size_t inside = 0, outside = 0;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    if (find_root(parent, i) != body) continue;
    for (std::size_t j = 0; j < spheres.size(); ++j) {
      if (find_root(parent, j) == body) continue;
      const double gap = distance(spheres[i], spheres[j]) - spheres[i].radius - spheres[j].radius;
      if (gap < best_gap) best_gap = gap, inside = i, outside = j;
    }
  }
  if (std::isfinite(best_gap))
    throw TemplateError("clump template: " + describe(spheres, outside) + " stands " + mm(best_gap) +
                        " apart from the nearest sphere of the clump, " + describe(spheres, inside) +
                        "; the spheres of a clump must touch (gap at most " + mm(tol) + ")");
}

}  // namespace

void check_template(std::span<const Sphere> spheres, const TemplateChecks& checks) {
  check_values(spheres, checks);
  check_overlaps(spheres, checks.touch_tolerance);
  check_connected(spheres, checks.touch_tolerance);
}

}  // namespace ballast::dem
