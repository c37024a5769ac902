#pragma once
// A progress line for long runs on stderr: simulated time, speed, ETA. On a terminal it rewrites one
// line; into a file or pipe it writes a line every ten seconds, so logs stay short.
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace ballast::dem {

class ProgressLine {
 public:
  ProgressLine(double start_time, double end_time, std::size_t spheres, bool quiet);
  // Call after steps; prints when enough wall time has passed since the last line.
  void update(double time, std::uint64_t steps);
  void finish(double time, std::uint64_t steps);

 private:
  void print(double time, std::uint64_t steps, bool last);
  using Clock = std::chrono::steady_clock;
  double start_time_, end_time_;
  std::size_t spheres_;
  bool quiet_, terminal_;
  Clock::time_point started_, printed_;
  std::uint64_t first_steps_ = 0;
  bool first_ = true;
};

}  // namespace ballast::dem
