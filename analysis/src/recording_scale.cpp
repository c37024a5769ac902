#include "ballast/analysis/recording_scale.h"

#include <vector>

namespace ballast::analysis {

Recording scaled(Recording r, const ComparisonScale& s) {
  const auto times = [&](const char* name, double factor) {
    if (!r.has(name)) return;
    std::vector<double> v = r.values(name);
    for (double& x : v) x *= factor;
    r.set(name, r.channel(name).unit, std::move(v));
  };
  times(channel::normal_force, s.force);
  times(channel::shear_force, s.force);
  times(channel::vertical_path, s.vertical);
  times(channel::shear_path, s.horizontal);
  r.meta.normal_load *= s.force;
  return r;
}

ComparisonScale inverse(const ComparisonScale& s) { return {1 / s.force, 1 / s.vertical, 1 / s.horizontal}; }

}  // namespace ballast::analysis
