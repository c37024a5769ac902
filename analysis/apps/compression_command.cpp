#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/metrics_json.h"
#include "ballast/analysis/recording_analysis.h"
#include "ballast/analysis/statistics.h"
#include "ballast/version.h"
#include "commands.h"
#include "options.h"

namespace ballast::analysis::cli {
namespace {

struct CompressionCommand {
  std::vector<std::string> files;
  std::string median_out, metrics_out, aligned_dir, reference = "medoid";
  bool skip_influence = false;
  AlignmentFlags alignment;
  WindowFlags windows;

  std::size_t reference_index(const std::vector<ForcePathSeries>& series, const AlignmentMethod& method) const {
    if (reference == "medoid") return medoid_reference(series, method);
    std::size_t used = 0;
    std::size_t index = 0;
    try {
      index = std::stoul(reference, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != reference.size() || index >= series.size())
      throw AnalysisError("--reference '" + reference + "': expected 'medoid' or an input index 0.." +
                          std::to_string(series.size() - 1));
    return index;
  }

  void run() const {
    const Inputs in = read_all(files);
    require_one_group(in.recordings, in.files, TestKind::compression);
    std::vector<ForcePathSeries> series;
    for (std::size_t k = 0; k < in.files.size(); ++k) series.push_back(force_path_of(in.recordings[k], in.files[k]));
    const TimeShiftOptions options = alignment.resolve();
    const CompressionSettings settings = windows.compression();
    const std::size_t ref = reference_index(series, options.method);

    const TimeShiftedMedian median = time_shifted_median(series, ref, options);
    nlohmann::json tests = nlohmann::json::array();
    for (std::size_t k = 0; k < series.size(); ++k) {
      nlohmann::json t = to_json(compression_metrics(series[k].force, series[k].path, settings));
      t["file"] = in.files[k];
      t["force_dtw_distance_to_reference_N"] = median.aligned[k].dtw_distance;
      tests.push_back(t);
    }
    nlohmann::json doc = {
        {"analysis", "compression"},
        {"code_version", code_version()},
        {"ballast", in.recordings.front().meta.ballast},
        {"source", to_string(in.recordings.front().meta.source)},
        {"inputs", in.files},
        {"alignment", to_json(options)},
        {"settings", to_json(settings)},
        {"reference", {{"choice", reference}, {"index", ref}, {"file", in.files[ref]}}},
        {"median", to_json(compression_metrics(median.force, median.path, settings))},
        {"tests", tests}};
    if (!skip_influence) doc["reference_influence"] = influence(series, in.files, options, settings);

    const nlohmann::json parameters = {{"analysis", "time-shifted median"}, {"inputs", in.files},
                                       {"reference", in.files[ref]}, {"alignment", to_json(options)}};
    if (!median_out.empty()) write_hdf5(to_recording(median, in.recordings, parameters), median_out);
    if (!aligned_dir.empty()) write_aligned(median, in, parameters);
    if (!metrics_out.empty()) write_json(metrics_out, doc);
  }

  // Each test carried onto the reference's time (Fig. 5a, steps 1 and 2): aligned_<k>.h5, k = input index.
  void write_aligned(const TimeShiftedMedian& median, const Inputs& in, const nlohmann::json& parameters) const {
    for (std::size_t k = 0; k < median.aligned.size(); ++k) {
      Recording r;
      r.meta = in.recordings[k].meta;
      r.meta.parameters = parameters;
      r.meta.parameters["aligned_input"] = in.files[k];
      r.set(channel::time, "s", median.time);
      r.set(channel::normal_force, "N", median.aligned[k].force);
      r.set(channel::vertical_path, "m", median.aligned[k].path);
      write_hdf5(r, std::filesystem::path(aligned_dir) / ("aligned_" + std::to_string(k) + ".h5"));
    }
  }

  // The median's metrics with every test as reference in turn, and their spread.
  static nlohmann::json influence(const std::vector<ForcePathSeries>& series, const std::vector<std::string>& files,
                                  const TimeShiftOptions& options, const CompressionSettings& settings) {
    Progress progress("median with each reference", series.size());
    nlohmann::json per = nlohmann::json::array();
    std::vector<double> b, settlement, initial;
    for (std::size_t r = 0; r < series.size(); ++r) {
      const TimeShiftedMedian m = time_shifted_median(series, r, options);
      const CompressionMetrics metrics = compression_metrics(m.force, m.path, settings);
      b.push_back(metrics.stiffness / 1e6);
      initial.push_back(metrics.initial_path / 1e-3);
      const bool has_settlement = !metrics.settlements.empty();
      if (has_settlement) settlement.push_back(median(metrics.settlements) / 1e-3);
      per.push_back({{"index", r},
                     {"file", files[r]},
                     {"B_kN_per_mm", b.back()},
                     {"settlement_median_mm", has_settlement ? nlohmann::json(settlement.back()) : nlohmann::json()},
                     {"initial_path_mm", initial.back()}});
      progress.step();
    }
    const auto spread = [](const std::vector<double>& v) {
      if (v.empty()) return nlohmann::json();
      const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
      return nlohmann::json{{"min", *lo}, {"max", *hi}, {"range", *hi - *lo}};
    };
    return {{"per_reference", per},
            {"B_kN_per_mm", spread(b)},
            {"settlement_median_mm", spread(settlement)},
            {"initial_path_mm", spread(initial)}};
  }
};

}  // namespace

void add_compression_command(CLI::App& app) {
  auto cmd = std::make_shared<CompressionCommand>();
  CLI::App* sub = app.add_subcommand("compression", "time-shifted median and B, settlement, initial path");
  sub->add_option("inputs", cmd->files, "compression recordings (.h5) of one ballast")->required()->check(CLI::ExistingFile);
  sub->add_option("--median", cmd->median_out, "median recording to write (.h5)");
  sub->add_option("--aligned-dir", cmd->aligned_dir,
                  "folder for each test carried onto the reference's time (aligned_<k>.h5), as in Fig. 5a");
  sub->add_option("--metrics", cmd->metrics_out, "metrics to write (.json)");
  sub->add_option("--reference", cmd->reference, "reference test: 'medoid' or an input index (0-based)")
      ->capture_default_str();
  sub->add_flag("--no-reference-influence", cmd->skip_influence,
                "skip recomputing the median with every test as reference");
  cmd->alignment.add_to(*sub);
  cmd->windows.add_compression_to(*sub);
  cmd->windows.add_study_to(*sub);
  sub->callback([cmd] { cmd->run(); });
}

}  // namespace ballast::analysis::cli
