#pragma once
// A one-line progress bar with rate and ETA for long downloads and generation runs.
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace ballast::data {

class ProgressBar {
 public:
  // Silent when out is nullptr. Redraws at most every `interval`.
  ProgressBar(std::ostream* out, std::string label,
              std::chrono::milliseconds interval = std::chrono::milliseconds(500));
  void update(std::uint64_t done, std::uint64_t total);  // total 0 = unknown
  void finish();                                         // ends the line if one was drawn

 private:
  std::ostream* out_;
  std::string label_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

// "12.3 MiB"
std::string human_bytes(double bytes);

}  // namespace ballast::data
