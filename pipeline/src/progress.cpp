#include "flow/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cmath>

namespace flow {

std::string format_duration(double s) {
  if (s < 0) return "?";
  char buf[32];
  long total = std::lround(s);
  if (s < 10) std::snprintf(buf, sizeof buf, "%.2fs", s);
  else if (total < 60) std::snprintf(buf, sizeof buf, "%lds", total);
  else if (total < 3600) std::snprintf(buf, sizeof buf, "%ldm%02lds", total / 60, total % 60);
  else std::snprintf(buf, sizeof buf, "%ldh%02ldm", total / 3600, (total % 3600) / 60);
  return buf;
}

Progress::Progress(std::FILE* out, bool terminal, std::size_t total, bool quiet)
    : out_(out), terminal_(terminal), quiet_(quiet), total_(total) {}

std::string Progress::counter() const {
  int width = static_cast<int>(std::to_string(total_).size());
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%*zu/%zu]", width, done_, total_);
  return buf;
}

void Progress::clear_line() {
  if (terminal_ && line_drawn_) {
    std::fputs("\r\033[K", out_);
    line_drawn_ = false;
  }
}

void Progress::started(const std::string& key) {
  if (quiet_ || terminal_) return;
  std::fprintf(out_, "%s start %s\n", counter().c_str(), key.c_str());
  std::fflush(out_);
}

void Progress::finished(const std::string& key, const std::string& outcome, double wall_s) {
  ++done_;
  if (quiet_) return;
  clear_line();
  std::string eta = eta_s_ >= 0 && done_ < total_ ? ", ETA " + format_duration(eta_s_) : "";
  std::fprintf(out_, "%s %s %s (%s%s)\n", counter().c_str(), outcome.c_str(), key.c_str(),
               format_duration(wall_s).c_str(), eta.c_str());
  std::fflush(out_);
}

void Progress::message(const std::string& text) {
  clear_line();
  std::fprintf(out_, "%s\n", text.c_str());
  std::fflush(out_);
}

void Progress::status(const std::vector<std::string>& running, double eta_s) {
  eta_s_ = eta_s;
  if (!terminal_ || quiet_) return;
  std::string line = counter() + " " + std::to_string(running.size()) + " running";
  if (!running.empty()) {
    line += ":";
    for (const auto& r : running) line += " " + r;
  }
  line += " | ETA " + format_duration(eta_s);
  winsize ws{};
  std::size_t width = ::ioctl(::fileno(out_), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 10 ? ws.ws_col : 100;
  if (line.size() >= width) line = line.substr(0, width - 4) + "...";
  std::fputs("\r\033[K", out_);
  std::fputs(line.c_str(), out_);
  std::fflush(out_);
  line_drawn_ = true;
}

void Progress::close() { clear_line(); }

}  // namespace flow
