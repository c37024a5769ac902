// The direct shear surrogate: the lower box moves at constant speed; the shear force rises
// monotonically to the published secant friction angle, and the plate first settles a little
// and then rises with the published dilation angle.
#include <algorithm>
#include <cmath>

#include "ballast/data/error.h"
#include "ballast/data/random.h"
#include "ballast/data/surrogate.h"

namespace ballast::data {

namespace {

// The paper's windows (Sect. 4): phi from the median shear force, psi from a line fit.
constexpr double kWindowStart = 15e-3, kWindowEnd = 25e-3;  // m of shear path

// Exponentially correlated noise, exact on a regular grid.
class Wander {
 public:
  Wander(double sd, double correlation_time, double dt)
      : sd_(sd), keep_(std::exp(-dt / correlation_time)), fresh_(sd * std::sqrt(1 - keep_ * keep_)) {}
  double next(Rng& rng) {
    if (!started_) value_ = rng.normal(0, sd_), started_ = true;
    else value_ = keep_ * value_ + fresh_ * rng.normal();
    return value_;
  }

 private:
  double sd_, keep_, fresh_, value_ = 0;
  bool started_ = false;
};

// Rise of the shear force, normalised so that its median over the window (its value at the
// window's middle, as it is monotonic) is 1.
struct ForceShape {
  double rise, hardening, length;
  double raw(double x) const { return 1 - std::exp(-x / rise) + hardening * x / length; }
  double operator()(double x) const { return raw(x) / raw(0.5 * (kWindowStart + kWindowEnd)); }
};

// Dilation without the contraction, normalised to a least-squares slope of 1 over the window.
struct DilationShape {
  double onset;
  double raw(double x) const { return x - onset * (1 - std::exp(-x / onset)); }
  double window_slope() const {
    const int n = 200;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i <= n; ++i) {
      const double x = kWindowStart + (kWindowEnd - kWindowStart) * i / n, y = raw(x);
      sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double m = n + 1;
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
  }
};

}  // namespace

SensorSeries simulate_shear(const ShearPlan& plan, const ShearProgramme& programme, const SurrogateKnobs& k,
                            const SensorPositions& positions, double sample_interval) {
  if (!(programme.speed > 0)) throw DataError("shear programme: the speed must be positive");
  if (plan.stop_path < kWindowEnd) throw DataError("shear surrogate: a test must reach 25 mm of shear path");
  Rng rng(plan.seed);
  const ForceShape force_shape{k.shear_force_rise, k.shear_hardening, programme.path};
  const DilationShape dilation{k.dilation_onset};
  const double dilation_scale = plan.tan_dilation / dilation.window_slope();
  Wander normal(k.normal_force_wander, 60, sample_interval), shear(k.shear_force_noise, 10, sample_interval),
      vertical(k.vertical_noise, 20, sample_interval);

  SensorSeries out;
  const long samples = long(std::floor(plan.stop_path / programme.speed / sample_interval)) + 1;
  for (long i = 0; i < samples; ++i) {
    const double t = double(i) * sample_interval, x = programme.speed * t;
    out.time.push_back(t);
    out.shear_path.push_back(x + rng.normal(0, k.shear_path_noise));
    out.normal_force.push_back(plan.normal_load + normal.next(rng) + rng.normal(0, k.load_cell_noise));
    out.shear_force.push_back(plan.tan_friction * plan.normal_load * force_shape(x) * (1 + shear.next(rng)));
    const double rise = dilation_scale * dilation.raw(x) -
                        plan.contraction * (1 - std::exp(-x / k.contraction_length)) + vertical.next(rng);
    const double settlement = -rise;  // the schema counts settlement positive
    const double tilt = plan.tilt_rate * x;
    const double gx = std::tan(tilt) * std::cos(plan.tilt_direction), gy = std::tan(tilt) * std::sin(plan.tilt_direction);
    for (int s = 0; s < 4; ++s)
      out.sensors[s].push_back(settlement + gx * positions[s][0] + gy * positions[s][1] +
                               rng.normal(0, k.sensor_noise_shear));
  }
  return out;
}

}  // namespace ballast::data
