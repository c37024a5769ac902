// The compression surrogate: a manual operator drives the force through the programme of Fig. 3,
// and a hysteretic path model turns the force history into the plate's vertical path.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "ballast/data/error.h"
#include "ballast/data/random.h"
#include "ballast/data/surrogate.h"

namespace ballast::data {

namespace {

enum class Phase { idle, ramp, hold, unload };

struct Segment {
  Phase phase;
  double duration;      // s
  double from, to;      // N (equal for holds, apart from relaxation)
  double creep = 0;     // m of path that creeps during this hold
  int branch = -1;      // the cycle whose loading branch this segment belongs to; -1 elsewhere
};

// Fig. 3 as a manual operator runs it: stepped loading through the levels, each held for `hold`
// (the first cycle's levels and the top level for `long_hold`), direct unloading to the force
// between cycles, and complete unloading at the end. Levels, hold times and rates vary.
std::vector<Segment> operator_programme(const CompressionProgramme& p, const CompressionPlan& plan,
                                        const SurrogateKnobs& k, Rng& rng) {
  if (p.levels.empty() || p.cycles < 1) throw DataError("compression programme: no levels or cycles");
  std::vector<Segment> s;
  s.push_back({Phase::idle, rng.uniform(5, k.initial_idle_max), 0, 0});
  double force = 0;
  for (int cycle = 0; cycle < p.cycles; ++cycle) {
    for (std::size_t i = 0; i < p.levels.size(); ++i) {
      const bool is_top = i + 1 == p.levels.size();
      const double target = p.levels[i] + rng.normal(0, k.level_deviation);
      s.push_back({Phase::ramp, std::abs(target - force) / rng.uniform(k.loading_rate[0], k.loading_rate[1]), force, target,
                   0.0, cycle});
      const double nominal = (cycle == 0 || is_top) ? p.long_hold : p.hold;
      const double duration = std::max(0.5 * nominal, nominal + rng.normal(0, k.hold_jitter) + rng.uniform(0, k.reaction_delay));
      double creep = is_top ? plan.settlement * k.top_creep_share : 0.0;
      if (cycle == 0 && i == 0) creep += plan.initial_path * k.initial_path_creep;
      const double relaxed = target - k.hold_relaxation * rng.uniform(0.5, 1.5);
      s.push_back({Phase::hold, duration, target, relaxed, creep, cycle});
      force = relaxed;
    }
    const bool last = cycle + 1 == p.cycles;
    const double between = last ? 0.0 : std::max(0.0, p.unload_level + rng.normal(0, 0.2 * k.level_deviation));
    s.push_back({Phase::unload, (force - between) / rng.uniform(k.unloading_rate[0], k.unloading_rate[1]), force, between});
    const double pause = std::max(0.0, p.unload_hold + rng.uniform(-k.unload_hold_jitter, k.unload_hold_jitter));
    s.push_back({Phase::hold, last ? rng.uniform(10, 30) : pause, between, between});
    force = between;
  }
  return s;
}

// Loading compliance: 1/B, rising near the top level (the flattening of Fig. 11b).
struct PathModel {
  double stiffness, top, knee, gain;
  double unload_compliance = 0;

  double excess(double f) const { return std::max(0.0, (f - knee) / (top - knee)); }
  // Path gained loading from a to b.
  double loading_path(double a, double b) const {
    const double ua = excess(a), ub = excess(b);
    return ((b - a) + gain * (top - knee) / 3.0 * (ub * ub * ub - ua * ua * ua)) / stiffness;
  }
};

double ease(double x) { return 0.5 - 0.5 * std::cos(std::numbers::pi * x); }

}  // namespace

SensorSeries simulate_compression(const CompressionPlan& plan, const CompressionProgramme& programme,
                                  const SurrogateKnobs& k, const SensorPositions& positions, double sample_interval) {
  Rng rng(plan.seed);
  const std::vector<Segment> segments = operator_programme(programme, plan, k, rng);
  const double top = programme.levels.back();
  PathModel model{plan.stiffness, top, k.flattening_start * top, k.flattening_gain};
  // Until the first unloading: a nominal cycle's elastic share, for the small recoveries in holds.
  const double hysteretic = plan.settlement * (1.0 - k.top_creep_share);
  model.unload_compliance =
      (model.loading_path(programme.unload_level, top) - hysteretic) / (top - programme.unload_level);
  // Each unloading ends where the next loading branch runs `settlement` to the right of this one:
  // measured at a reference force inside B's window, whatever the manual levels were.
  const double reference_force = programme.levels[programme.levels.size() / 2];
  double path_at_reference = std::nan("");
  const double initial_force = k.initial_path_force * programme.levels.front();
  const double initial_instant = plan.initial_path * (1.0 - k.initial_path_creep);

  SensorSeries out;
  const int per_sample = std::max(1, int(std::lround(sample_interval / k.fine_step)));
  const double dt = sample_interval / per_sample;
  double path = 0, force = 0, peak_force = 0;
  long step = 0;
  int branch = -1;
  auto record = [&] {
    const long now = step++;
    if (now % per_sample != 0) return;
    out.time.push_back(double(now) * dt);
    out.loading_branch.push_back(branch);
    out.normal_force.push_back(force + rng.normal(0, k.load_cell_noise));
    const double tilt = plan.tilt_per_path * path;
    const double gx = std::tan(tilt) * std::cos(plan.tilt_direction), gy = std::tan(tilt) * std::sin(plan.tilt_direction);
    for (int s = 0; s < 4; ++s)
      out.sensors[s].push_back(path + gx * positions[s][0] + gy * positions[s][1] +
                               rng.normal(0, k.sensor_noise_compression));
  };
  for (const Segment& seg : segments) {
    branch = seg.branch;
    const long steps = std::max(1L, std::lround(seg.duration / dt));
    for (long i = 0; i < steps; ++i) {
      record();
      const double x0 = double(i) / double(steps), x1 = double(i + 1) / double(steps);
      const double f0 = force;
      const double f1 = seg.phase == Phase::ramp || seg.phase == Phase::unload ? seg.from + (seg.to - seg.from) * ease(x1)
                        : seg.phase == Phase::hold ? seg.from + (seg.to - seg.from) * (1 - std::exp(-5 * x1))
                                                   : 0.0;
      if (seg.phase == Phase::unload && i == 0 && !std::isnan(path_at_reference) && seg.from > seg.to) {
        const double end = path_at_reference - model.loading_path(seg.to, reference_force) + plan.settlement;
        if (path > end) model.unload_compliance = (path - end) / (seg.from - seg.to);
        path_at_reference = std::nan("");
      }
      if (f1 > f0 && f0 < reference_force && f1 >= reference_force && std::isnan(path_at_reference))
        path_at_reference = path + model.loading_path(f0, reference_force);
      path += f1 > f0 ? model.loading_path(f0, f1) : model.unload_compliance * (f1 - f0);
      if (f1 > peak_force) {
        // The initial path: stones re-orient and break under the first, smallest loads.
        path += initial_instant * (std::exp(-peak_force / initial_force) - std::exp(-f1 / initial_force));
        peak_force = f1;
      }
      if (seg.phase == Phase::hold) {
        const double tau = std::min(30.0, seg.duration / 4);
        path += seg.creep * (std::exp(-x0 * seg.duration / tau) - std::exp(-x1 * seg.duration / tau)) /
                (1 - std::exp(-seg.duration / tau));
      }
      force = f1;
    }
  }
  record();
  return out;
}

double loading_stiffness(const SensorSeries& s, double f_lo, double f_hi) {
  std::map<int, std::array<double, 5>> sums;  // per branch: n, sum p, sum F, sum p^2, sum p F
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    const double f = s.normal_force[i];
    if (s.loading_branch[i] < 0 || f < f_lo || f > f_hi) continue;
    const double p = (s.sensors[0][i] + s.sensors[1][i] + s.sensors[2][i] + s.sensors[3][i]) / 4;
    auto& a = sums[s.loading_branch[i]];
    a[0] += 1, a[1] += p, a[2] += f, a[3] += p * p, a[4] += p * f;
  }
  double total = 0;
  int branches = 0;
  for (const auto& [branch, a] : sums) {
    const double denominator = a[0] * a[3] - a[1] * a[1];
    if (a[0] < 2 || denominator <= 0) continue;
    total += (a[0] * a[4] - a[1] * a[2]) / denominator;
    ++branches;
  }
  if (branches == 0) throw DataError("compression surrogate: no loading branch has samples in B's force window");
  return total / branches;
}

CompressionPlan calibrate_stiffness(CompressionPlan plan, const CompressionProgramme& programme, const SurrogateKnobs& k,
                                    const SensorPositions& positions, double sample_interval) {
  if (programme.levels.size() < 3) throw DataError("compression programme: B's window needs at least three levels");
  const double f_lo = programme.levels[1], f_hi = programme.levels[programme.levels.size() - 2];
  const double target = plan.stiffness;
  for (int iteration = 0; iteration < 3; ++iteration) {
    const double measured = loading_stiffness(simulate_compression(plan, programme, k, positions, sample_interval), f_lo, f_hi);
    plan.stiffness *= target / measured;
  }
  return plan;
}

}  // namespace ballast::data
