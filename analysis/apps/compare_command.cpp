#include <memory>
#include <numbers>
#include <string>

#include "ballast/analysis/comparison.h"
#include "ballast/config.h"
#include "ballast/analysis/error.h"
#include "ballast/analysis/metrics_json.h"
#include "ballast/analysis/recording_analysis.h"
#include "ballast/analysis/recording_scale.h"
#include "ballast/version.h"
#include "commands.h"
#include "options.h"

namespace ballast::analysis::cli {
namespace {

constexpr double deg = 180 / std::numbers::pi;

struct CompareCommand {
  std::string experiment, simulation, metrics_out, scaled_out, scale_from;
  AlignmentFlags alignment;
  WindowFlags windows;
  ComparisonScale scale;

  void run() {
    if (!scale_from.empty()) {
      scale = load_study(scale_from).comparison;
    }
    const Inputs in = read_all({experiment, simulation});
    const Recording& e = in.recordings[0];
    const Recording s = scaled(in.recordings[1], scale);
    if (e.meta.test_kind != s.meta.test_kind)
      throw AnalysisError(simulation + ": test_kind '" + to_string(s.meta.test_kind) + "' differs from " + experiment +
                          "'s '" + to_string(e.meta.test_kind) + "'");
    nlohmann::json doc = {{"analysis", "comparison"},  {"code_version", code_version()},
                          {"experiment", experiment},   {"simulation", simulation},
                          {"ballast", e.meta.ballast},  {"test_kind", to_string(e.meta.test_kind)},
                          {"simulation_scale",
                           {{"force", scale.force}, {"vertical", scale.vertical}, {"horizontal", scale.horizontal}}}};
    if (e.meta.test_kind == TestKind::compression) {
      const TimeShiftOptions options = alignment.resolve();
      const CompressionSettings settings = windows.compression();
      const ForcePathSeries fe = force_path_of(e, experiment), fs = force_path_of(s, simulation);
      doc["alignment"] = to_json(options);
      doc["settings"] = to_json(settings);
      doc["errors"] = to_json(compare_compression(fe, fs, options));
      doc["experiment_metrics"] = to_json(compression_metrics(fe.force, fe.path, settings));
      doc["simulation_metrics"] = to_json(compression_metrics(fs.force, fs.path, settings));
    } else {
      const ShearWindow w = windows.shear();
      const ShearSeries se = shear_series_of(e, experiment), ss = shear_series_of(s, simulation);
      const std::vector<double> ve = dilation_of(se.vertical_path), vs = dilation_of(ss.vertical_path);
      doc["window"] = to_json(w);
      doc["errors"] = to_json(compare_shear({se.shear_path, ve, se.shear_force}, {ss.shear_path, vs, ss.shear_force}));
      const auto angles = [&](const ShearSeries& x, const std::vector<double>& v, const Recording& r,
                              const std::string& name) {
        return nlohmann::json{
            {"psi_deg", dilation_angle(x.shear_path, v, w) * deg},
            {"phi_deg", secant_friction_angle(x.shear_path, x.shear_force, normal_load_of(r, name), w) * deg}};
      };
      doc["experiment_metrics"] = angles(se, ve, e, experiment);
      doc["simulation_metrics"] = angles(ss, vs, s, simulation);
    }
    if (!scaled_out.empty()) write_hdf5(s, scaled_out);
    write_json(metrics_out, doc);
  }
};

}  // namespace

void add_compare_command(CLI::App& app) {
  auto cmd = std::make_shared<CompareCommand>();
  CLI::App* sub = app.add_subcommand("compare", "Eq. 1 relative errors and metrics of experiment vs simulation");
  sub->add_option("--experiment", cmd->experiment, "measured (median) recording (.h5)")->required()->check(CLI::ExistingFile);
  sub->add_option("--simulation", cmd->simulation, "simulated (median) recording (.h5)")->required()->check(CLI::ExistingFile);
  sub->add_option("--metrics", cmd->metrics_out, "comparison to write (.json)")->required();
  sub->add_option("--scaled-simulation", cmd->scaled_out, "the simulation as compared, after --scale-* (.h5)");
  cmd->alignment.add_to(*sub);
  cmd->windows.add_compression_to(*sub);
  cmd->windows.add_shear_to(*sub);
  cmd->windows.add_study_to(*sub);
  auto* f = sub->add_option("--scale-force", cmd->scale.force, "multiply the simulation's forces (reduced box: area ratio)")
                ->check(CLI::PositiveNumber)
                ->capture_default_str();
  auto* v = sub->add_option("--scale-vertical", cmd->scale.vertical, "multiply the simulation's vertical path (height ratio)")
                ->check(CLI::PositiveNumber)
                ->capture_default_str();
  auto* h = sub->add_option("--scale-horizontal", cmd->scale.horizontal,
                            "multiply the simulation's shear path (length ratio)")
                ->check(CLI::PositiveNumber)
                ->capture_default_str();
  sub->add_option("--scale-from", cmd->scale_from,
                  "take the three scales from a study file's comparison section (e.g. check-config -m output)")
      ->check(CLI::ExistingFile)
      ->excludes(f)
      ->excludes(v)
      ->excludes(h);
  sub->callback([cmd] { cmd->run(); });
}

}  // namespace ballast::analysis::cli
