#include "ballast/analysis/diagnosis/coordinate_descent.h"

#include <map>

#include "ballast/analysis/error.h"

namespace ballast::analysis::diagnosis {

DescentMinimum coordinate_descent(const std::function<double(const std::vector<double>&)>& f,
                                  const std::vector<Coordinate>& coordinates, const DescentSettings& settings) {
  if (coordinates.empty()) throw AnalysisError("coordinate_descent: no coordinates");
  DescentMinimum m;
  std::map<std::vector<double>, double> seen;
  const auto at = [&](const std::vector<double>& x) {
    const auto [it, fresh] = seen.try_emplace(x, 0.0);
    if (fresh) {
      it->second = f(x);
      ++m.evaluations;
    }
    return it->second;
  };
  for (const Coordinate& c : coordinates) m.x.push_back(c.x0);
  m.value = at(m.x);
  while (m.sweeps < settings.max_sweeps) {
    ++m.sweeps;
    const double start = m.value;
    for (std::size_t k = 0; k < coordinates.size(); ++k) {
      const Coordinate& c = coordinates[k];
      const auto along = [&](double t) {
        std::vector<double> x = m.x;
        x[k] = t;
        return at(x);
      };
      const Minimum line = line_minimum(along, m.x[k], c.spacing, 1, c.lo, c.hi, settings.line);
      if (line.value < m.value) {
        m.x[k] = line.x;
        m.value = line.value;
      }
    }
    // Also where nothing is finite yet: further sweeps would only look at the same points.
    if (!(start - m.value > settings.line.tolerance)) {
      m.converged = true;
      break;
    }
  }
  return m;
}

}  // namespace ballast::analysis::diagnosis
