#include <memory>
#include <numbers>
#include <string>

#include "ballast/analysis/error.h"
#include "ballast/analysis/metrics_json.h"
#include "ballast/analysis/recording_analysis.h"
#include "ballast/version.h"
#include "commands.h"
#include "options.h"

namespace ballast::analysis::cli {
namespace {

constexpr double deg = 180 / std::numbers::pi;

// psi and phi of one curve; a test stopped before the window gets null and the reason.
nlohmann::json angles(std::span<const double> x, std::span<const double> vertical, std::span<const double> force,
                      double load, const ShearWindow& w) {
  nlohmann::json out;
  try {
    out["psi_deg"] = dilation_angle(x, dilation_of(vertical), w) * deg;
  } catch (const AnalysisError& e) {
    out["psi_deg"] = nullptr;
    out["psi_note"] = e.what();
  }
  try {
    out["phi_deg"] = secant_friction_angle(x, force, load, w) * deg;
  } catch (const AnalysisError& e) {
    out["phi_deg"] = nullptr;
    out["phi_note"] = e.what();
  }
  return out;
}

struct ShearCommand {
  std::vector<std::string> files;
  std::string median_out, metrics_out;
  double step_mm = 0.1;
  WindowFlags windows;

  void run() const {
    const Inputs in = read_all(files);
    require_one_group(in.recordings, in.files, TestKind::shear);
    std::vector<ShearSeries> series;
    for (std::size_t k = 0; k < in.files.size(); ++k) series.push_back(shear_series_of(in.recordings[k], in.files[k]));
    const ShearWindow window = windows.shear();
    const ShearMedian m = shear_median(series, {step_mm * 1e-3, true});
    const double load = normal_load_of(in.recordings.front(), in.files.front());

    nlohmann::json med = angles(m.shear_path, m.vertical_path, m.shear_force, load, window);
    if (med["psi_deg"].is_null() || med["phi_deg"].is_null())
      throw AnalysisError("median of " + std::to_string(files.size()) +
                          " shear tests: " + med.value("psi_note", med.value("phi_note", std::string())));
    nlohmann::json tests = nlohmann::json::array();
    for (std::size_t k = 0; k < series.size(); ++k) {
      nlohmann::json t = angles(series[k].shear_path, series[k].vertical_path, series[k].shear_force,
                                normal_load_of(in.recordings[k], in.files[k]), window);
      t["file"] = in.files[k];
      tests.push_back(t);
    }
    const nlohmann::json doc = {{"analysis", "shear"},
                                {"code_version", code_version()},
                                {"ballast", in.recordings.front().meta.ballast},
                                {"source", to_string(in.recordings.front().meta.source)},
                                {"normal_load_kN", load / 1e3},
                                {"inputs", in.files},
                                {"grid_step_mm", step_mm},
                                {"window", to_json(window)},
                                {"median", med},
                                {"tests", tests}};
    const nlohmann::json parameters = {{"analysis", "shear median"}, {"inputs", in.files}, {"grid_step_mm", step_mm}};
    if (!median_out.empty()) write_hdf5(to_recording(m, in.recordings, parameters), median_out);
    if (!metrics_out.empty()) write_json(metrics_out, doc);
  }
};

}  // namespace

void add_shear_command(CLI::App& app) {
  auto cmd = std::make_shared<ShearCommand>();
  CLI::App* sub = app.add_subcommand("shear", "pointwise median over shear path and psi, phi");
  sub->add_option("inputs", cmd->files, "shear recordings (.h5) of one ballast and normal load")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--median", cmd->median_out, "median recording to write (.h5)");
  sub->add_option("--metrics", cmd->metrics_out, "metrics to write (.json)");
  sub->add_option("--grid-step", cmd->step_mm, "shear path grid of the median [mm]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->windows.add_shear_to(*sub);
  cmd->windows.add_study_to(*sub);
  sub->callback([cmd] { cmd->run(); });
}

}  // namespace ballast::analysis::cli
