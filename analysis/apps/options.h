#pragma once
// Options shared by the subcommands of `analyse`, registered on a CLI11 (sub)command.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/analysis/compression_metrics.h"
#include "ballast/analysis/shear_metrics.h"
#include "ballast/analysis/time_shifted_median.h"
#include "ballast/recording.h"

namespace ballast::analysis::cli {

struct AlignmentFlags {
  std::string search = "fast", cost = "absolute", step = "symmetric1", run_value = "mean";
  std::size_t radius = 1;
  bool keep_path_offsets = false;
  void add_to(CLI::App& app);
  TimeShiftOptions resolve() const;  // throws AnalysisError for unknown names
};

// Windows in the paper's units on the command line, SI inside. --study derives them from the
// load programme (see analysis/README.md) unless they are given explicitly.
struct WindowFlags {
  std::vector<double> b_window_kn{15, 25};
  double settlement_force_kn = 17.5;
  std::vector<double> shear_window_mm{15, 25};
  std::string study, profile;
  CLI::Option* b_window = nullptr;
  CLI::Option* settlement = nullptr;
  CLI::Option* shear_window = nullptr;
  void add_compression_to(CLI::App& app);
  void add_shear_to(CLI::App& app);
  void add_study_to(CLI::App& app);
  CompressionSettings compression() const;
  ShearWindow shear() const;
};

struct Inputs {
  std::vector<std::string> files;
  std::vector<Recording> recordings;
};
Inputs read_all(const std::vector<std::string>& files);  // throws naming the file

// Writes `doc` atomically with a trailing newline.
void write_json(const std::string& path, const nlohmann::json& doc);

// Prints "[done/total] what, elapsed s, ETA s" to stderr.
class Progress {
 public:
  Progress(std::string what, std::size_t total);
  void step();

 private:
  std::string what_;
  std::size_t total_, done_ = 0;
  double start_;
};

}  // namespace ballast::analysis::cli
