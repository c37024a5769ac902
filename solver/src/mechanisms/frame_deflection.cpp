#include "ballast/dem/mechanisms/frame_deflection.h"

namespace ballast::dem {

void add_frame_deflection(Recording& r, double compliance) {
  const std::vector<double>& force = r.values(channel::normal_force);
  std::vector<double> path = r.values(channel::vertical_path);
  if (path.empty() || compliance == 0) return;
  for (std::size_t k = 0; k < path.size(); ++k) path[k] += compliance * (force[k] - force.front());
  r.set(channel::vertical_path, r.channel(channel::vertical_path).unit, std::move(path));
}

}  // namespace ballast::dem
