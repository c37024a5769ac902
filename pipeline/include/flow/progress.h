#pragma once
// What the user sees while jobs run: on a terminal a status line redrawn in place (done/total,
// running jobs, ETA); otherwise plain lines, one per event, for logs and CI.
#include <cstdio>
#include <string>
#include <vector>

namespace flow {

class Progress {
 public:
  Progress(std::FILE* out, bool terminal, std::size_t total, bool quiet);
  void started(const std::string& key);
  void finished(const std::string& key, const std::string& outcome, double wall_s);
  void message(const std::string& text);
  // Redraws the status line (terminal only).
  void status(const std::vector<std::string>& running, double eta_s);
  void close();
  std::size_t done() const { return done_; }

 private:
  void clear_line();
  std::string counter() const;
  std::FILE* out_;
  bool terminal_, quiet_;
  std::size_t total_, done_ = 0;
  bool line_drawn_ = false;
  double eta_s_ = -1;
};

std::string format_duration(double seconds);

}  // namespace flow
