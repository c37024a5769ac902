#include "ballast/dem/io/progress.h"

#include <unistd.h>

#include <cmath>

namespace ballast::dem {

ProgressLine::ProgressLine(double start_time, double end_time, std::size_t spheres, bool quiet)
    : start_time_(start_time),
      end_time_(end_time),
      spheres_(spheres),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) != 0),
      started_(Clock::now()),
      printed_(started_) {}

void ProgressLine::update(double time, std::uint64_t steps) {
  if (first_) {
    first_ = false;
    first_steps_ = steps;
    started_ = Clock::now();
    printed_ = started_;
    return;
  }
  const double since = std::chrono::duration<double>(Clock::now() - printed_).count();
  if (!quiet_ && since >= (terminal_ ? 0.5 : 10.0)) print(time, steps, false);
}

void ProgressLine::finish(double time, std::uint64_t steps) {
  if (!quiet_) print(time, steps, true);
}

void ProgressLine::print(double time, std::uint64_t steps, bool last) {
  printed_ = Clock::now();
  const double wall = std::chrono::duration<double>(printed_ - started_).count();
  const double done = steps > first_steps_ ? static_cast<double>(steps - first_steps_) : 0.0;
  const double rate = wall > 0 ? done / wall : 0.0;
  const double left = time > start_time_ ? wall * (end_time_ - time) / (time - start_time_) : 0.0;
  const int eta = static_cast<int>(std::lround(std::max(left, 0.0)));
  std::fprintf(stderr, "%st = %.6g / %.6g s  %.3g steps/s  %.3g sphere-steps/s  %s %02d:%02d:%02d%s",
               terminal_ ? "\r" : "", time, end_time_, rate, rate * static_cast<double>(spheres_),
               last ? "wall" : "ETA", (last ? static_cast<int>(wall) : eta) / 3600,
               (last ? static_cast<int>(wall) : eta) / 60 % 60, (last ? static_cast<int>(wall) : eta) % 60,
               terminal_ && !last ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace ballast::dem
