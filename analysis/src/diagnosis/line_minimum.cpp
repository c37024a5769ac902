#include "ballast/analysis/diagnosis/line_minimum.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "ballast/analysis/error.h"

namespace ballast::analysis::diagnosis {
namespace {

constexpr double kGolden = 1.618033988749895;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Point {
  double x = 0, f = 0;
};

}  // namespace

Minimum line_minimum(const std::function<double(double)>& f, double x0, double spacing, int reach, double lo,
                     double hi, const MinimiseSettings& settings) {
  if (!(spacing > 0)) throw AnalysisError("line_minimum: the spacing must be positive, not " + std::to_string(spacing));
  if (reach < 1) throw AnalysisError("line_minimum: the reach must be at least 1, not " + std::to_string(reach));
  if (!(lo < hi)) throw AnalysisError("line_minimum: empty interval [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  Minimum out;
  std::map<double, double> seen;  // grid points clamped onto a bound are evaluated once
  auto at = [&](double x) {
    x = std::clamp(x, lo, hi);
    if (const auto found = seen.find(x); found != seen.end()) return Point{x, found->second};
    ++out.evaluations;
    const double v = f(x);
    return Point{x, seen[x] = std::isnan(v) ? kInfinity : v};
  };
  auto budget_left = [&] { return out.evaluations < settings.max_evaluations; };
  auto done = [&](const Point& best) {
    out.x = best.x;
    out.value = best.f;
    out.samples.assign(seen.begin(), seen.end());
    return out;
  };

  for (double x : line_grid(x0, spacing, reach, lo, hi)) at(x);
  std::vector<Point> grid;
  for (const auto& [x, v] : seen) grid.push_back({x, v});
  const auto best = std::min_element(grid.begin(), grid.end(), [](const Point& a, const Point& b) { return a.f < b.f; });
  if (!std::isfinite(best->f) || grid.size() < 2) return done(*best);
  Point l, m = *best, r;
  if (best != grid.begin() && best + 1 != grid.end()) {
    l = *(best - 1);
    r = *(best + 1);
  } else {
    // The best is at the grid's end: walk on from its neighbour through it while f falls.
    Point a = best == grid.begin() ? grid[1] : grid[grid.size() - 2], b = *best;
    Point c = at(b.x + kGolden * (b.x - a.x));
    while (c.f < b.f && c.x != b.x && budget_left()) {
      a = b;
      b = c;
      c = at(b.x + kGolden * (b.x - a.x));
    }
    if (c.f < b.f) return done(c);  // the budget ran out while f still fell
    m = b;
    l = a.x < c.x ? a : c;
    r = a.x < c.x ? c : a;
  }

  // Narrow [l, r] round m, the best point so far.
  const double min_move = std::max(0.25 * settings.x_tolerance, 1e-12 * (1 + std::abs(m.x)));
  while (true) {
    if (std::max(l.f, r.f) - m.f < settings.tolerance || (r.x - l.x) / 2 <= settings.x_tolerance) {
      out.converged = true;
      break;
    }
    if (!budget_left()) break;
    const bool right_larger = r.x - m.x > m.x - l.x;
    double u = m.x + (1 - 1 / kGolden) * (right_larger ? r.x - m.x : l.x - m.x);  // golden section
    const double p = (m.x - l.x) * (m.f - r.f), q = (m.x - r.x) * (m.f - l.f);
    if (std::isfinite(l.f) && std::isfinite(r.f) && p != q) {
      const double vertex = m.x - 0.5 * ((m.x - l.x) * p - (m.x - r.x) * q) / (p - q);
      if (vertex > l.x && vertex < r.x) u = vertex;
    }
    // A point too close to m teaches nothing: move it off m towards the larger side.
    if (std::abs(u - m.x) < min_move) u = m.x + (right_larger ? min_move : -min_move);
    const Point n = at(u);
    if (n.f < m.f) {
      (n.x < m.x ? r : l) = m;
      m = n;
    } else {
      (n.x < m.x ? l : r) = n;
    }
  }
  return done(m);
}

std::vector<double> line_grid(double x0, double spacing, int reach, double lo, double hi) {
  std::vector<double> grid;
  for (int j = -reach; j <= reach; ++j) grid.push_back(std::clamp(x0 + j * spacing, lo, hi));
  return grid;
}

}  // namespace ballast::analysis::diagnosis
