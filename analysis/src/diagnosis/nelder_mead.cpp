#include "ballast/analysis/diagnosis/nelder_mead.h"

#include <algorithm>
#include <cmath>

#include "ballast/analysis/error.h"

namespace ballast::analysis::diagnosis {
namespace {

struct Vertex {
  std::vector<double> x;
  double f = 0;
};

std::vector<double> along(const std::vector<double>& from, const std::vector<double>& to, double t) {
  std::vector<double> out(from.size());
  for (std::size_t i = 0; i < from.size(); ++i) out[i] = from[i] + t * (to[i] - from[i]);
  return out;
}

}  // namespace

Minimum nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                    const std::vector<double>& step, const MinimiseSettings& settings) {
  if (x0.empty()) throw AnalysisError("nelder_mead: no parameters");
  if (step.size() != x0.size())
    throw AnalysisError("nelder_mead: " + std::to_string(step.size()) + " steps for " + std::to_string(x0.size()) +
                        " parameters");
  Minimum out;
  auto eval = [&](std::vector<double> x) {
    ++out.evaluations;
    const double v = f(x);
    return Vertex{std::move(x), v};
  };
  std::vector<Vertex> simplex{eval(x0)};
  for (std::size_t i = 0; i < x0.size(); ++i) {
    std::vector<double> x = x0;
    x[i] += step[i];
    simplex.push_back(eval(std::move(x)));
  }
  auto by_value = [](const Vertex& a, const Vertex& b) { return a.f < b.f; };
  while (true) {
    std::sort(simplex.begin(), simplex.end(), by_value);
    double spread = 0;
    for (const Vertex& v : simplex)
      for (std::size_t i = 0; i < x0.size(); ++i) spread = std::max(spread, std::abs(v.x[i] - simplex.front().x[i]));
    if (simplex.back().f - simplex.front().f < settings.tolerance && spread <= settings.x_tolerance) {
      out.converged = true;
      break;
    }
    if (out.evaluations >= settings.max_evaluations) break;
    std::vector<double> centroid(x0.size(), 0.0);
    for (std::size_t v = 0; v + 1 < simplex.size(); ++v)
      for (std::size_t i = 0; i < x0.size(); ++i) centroid[i] += simplex[v].x[i] / static_cast<double>(x0.size());
    Vertex& worst = simplex.back();
    const Vertex reflected = eval(along(centroid, worst.x, -1.0));
    if (reflected.f < simplex.front().f) {
      const Vertex expanded = eval(along(centroid, worst.x, -2.0));
      worst = expanded.f < reflected.f ? expanded : reflected;
    } else if (reflected.f < simplex[simplex.size() - 2].f) {
      worst = reflected;
    } else {
      const bool outside = reflected.f < worst.f;
      const Vertex contracted = eval(along(centroid, outside ? reflected.x : worst.x, 0.5));
      if (contracted.f < std::min(worst.f, reflected.f)) {
        worst = contracted;
      } else {
        for (std::size_t v = 1; v < simplex.size(); ++v) simplex[v] = eval(along(simplex.front().x, simplex[v].x, 0.5));
      }
    }
  }
  out.x = simplex.front().x;
  out.value = simplex.front().f;
  return out;
}

}  // namespace ballast::analysis::diagnosis
