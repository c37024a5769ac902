#include "ballast/data/progress.h"

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace ballast::data {

std::string human_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (bytes >= 1024 && u < 4) bytes /= 1024, ++u;
  char text[32];
  std::snprintf(text, sizeof text, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
  return text;
}

ProgressBar::ProgressBar(std::ostream* out, std::string label, std::chrono::milliseconds interval)
    : out_(out), label_(std::move(label)), interval_(interval), start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressBar::update(std::uint64_t done, std::uint64_t total) {
  if (!out_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < interval_ && !(total > 0 && done >= total && drawn_)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? double(done) / elapsed : 0;
  // Appending throughout: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string line = "\r";
  line += label_;
  line += "  ";
  if (total > 0) {
    const double fraction = std::min(1.0, double(done) / double(total));
    const int width = 30, filled = int(fraction * width);
    line += '[';
    line += std::string(filled, '#');
    line += std::string(width - filled, ' ');
    line += "] ";
    char pct[16];
    std::snprintf(pct, sizeof pct, "%3.0f%%  ", 100 * fraction);
    line += pct;
    line += human_bytes(double(done));
    line += " / ";
    line += human_bytes(double(total));
    if (rate > 0) {
      char eta[32];
      std::snprintf(eta, sizeof eta, "  ETA %.0f s", double(total - std::min(done, total)) / rate);
      line += "  " + human_bytes(rate) + "/s" + eta;
    }
  } else {
    line += human_bytes(double(done)) + (rate > 0 ? "  " + human_bytes(rate) + "/s" : "");
  }
  *out_ << line << std::flush;
  drawn_ = true;
}

void ProgressBar::finish() {
  if (out_ && drawn_) *out_ << '\n' << std::flush;
  drawn_ = false;
}

}  // namespace ballast::data
