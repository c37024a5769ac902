// The discrepancy diagnosis on a folder of recordings (results schema): where the model disagrees,
// which mechanism explains it, the refit, as JSON and as a Markdown report section.
#include <cstdio>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "ballast/analysis/recording_scale.h"
#include "ballast/atomic_file.h"
#include "refit_options.h"
#include "study_options.h"

using namespace ballast;
using namespace ballast::analysis::diagnosis;

int main(int argc, char** argv) {
  CLI::App app{"Discrepancy diagnosis: locate the mismatch between a model and recordings by test phase, in "
               "units of the recordings' repeat scatter; rank the catalogue's mechanisms; refit the best."};
  std::string model, recordings, out, report, steps_file;
  StudyOptions study_options;
  std::string cache = "results/diagnosis-cache", recordings_scale = "profile", ballast, tests = "all";
  std::vector<std::uint64_t> seeds = {1, 2, 3};
  std::vector<std::string> mechanisms;
  bool no_refit = false;
  study_options.add_to(app);
  app.add_option("--model", model, "the study's model to diagnose (e.g. calcite_hm)")->required();
  app.add_option("--recordings", recordings, "folder of .h5 recordings (parse-recordings output)")->required();
  app.add_option("--ballast", ballast, "read only this ballast's recordings (default: the folder must hold one)");
  app.add_option("--tests", tests, "compression | all: which of the recorded tests to diagnose")
      ->check(CLI::IsMember({"compression", "all"}))
      ->capture_default_str();
  app.add_option("--seeds", seeds, "specimen seeds of the simulations")->capture_default_str();
  app.add_option("--mechanisms", mechanisms, "candidates (default: every registered one that applies)");
  app.add_option("--steps", steps_file, "JSON of sensitivity steps per mechanism, e.g. {\"frame_compliance\": {\"compliance\": 1e-7}}");
  app.add_flag("--no-refit", no_refit, "rank only");
  DiagnosisSettings s;
  app.add_option("--fit-start", s.start_fit,
                 "first fit this parameter of the model (young) to the recordings' compression slope B on the "
                 "seeds, as the paper fitted its Hertz-Mindlin set, and diagnose from there");
  add_refit_options(app, s);
  app.add_option("--recordings-scale", recordings_scale,
                 "profile: carry full-scale recordings onto the profile's box by the inverse of its comparison "
                 "scales (forces / area ratio, paths / height and length ratios); none: take them as they are")
      ->check(CLI::IsMember({"profile", "none"}))
      ->capture_default_str();
  app.add_option("--cache", cache, "simulation cache folder")->capture_default_str();
  app.add_option("--out", out, "diagnosis JSON")->required();
  app.add_option("--report", report, "Markdown section (for make-report --section)");
  CLI11_PARSE(app, argc, argv);
  try {
    const Study study = study_options.load();
    if (!s.start_fit.empty()) dem::find_model_parameter(s.start_fit);  // an unknown name fails before any run
    s.seeds = seeds;
    s.mechanisms = mechanisms;
    s.refit_enabled = !no_refit;
    if (!steps_file.empty()) {
      std::ifstream in(steps_file);
      if (!in) throw ConfigError(steps_file + ": cannot open");
      s.steps = nlohmann::json::parse(in);
    }
    std::vector<Recording> measured;
    for (Recording& r : read_recordings(recordings))
      if ((ballast.empty() || r.meta.ballast == ballast) && (tests == "all" || r.meta.test_kind == TestKind::compression))
        measured.push_back(std::move(r));
    if (measured.empty())
      throw ConfigError(recordings + ": no recordings" + (ballast.empty() ? "" : " of ballast '" + ballast + "'") +
                        (tests == "all" ? "" : " of the compression test"));
    const ComparisonScale onto = recordings_scale == "profile" ? analysis::inverse(study.comparison) : ComparisonScale{};
    bool surrogate = false;
    for (Recording& r : measured) {
      r = analysis::scaled(std::move(r), onto);
      surrogate = surrogate || r.meta.source == Source::surrogate;
    }
    // What the reader must know before any number: where the recordings come from and their scale.
    std::ostringstream provenance;
    if (surrogate)
      provenance << "**Computed from surrogate recordings** (bundled stand-ins for the measurements, "
                    "data/README.md), not from the measured ones.\n\n";
    if (!(onto == ComparisonScale{}))
      provenance << "Recordings carried onto the '" << study.profile << "' profile's box"
                 << study_options.patched_as() << ": forces x " << onto.force
                 << ", vertical path x " << onto.vertical << ", shear path x " << onto.horizontal << ".\n\n";
    VariantRunner runner(study, model, cache);
    const Diagnosis d = diagnose(runner, model_variant(study, model), measured, s);
    std::fputs((provenance.str() + d.lead()).c_str(), stdout);
    nlohmann::json doc = d.to_json();
    doc["recordings"] = {{"folder", recordings},
                         {"source", surrogate ? "surrogate" : "experiment"},
                         {"scale", {{"force", onto.force}, {"vertical", onto.vertical}, {"horizontal", onto.horizontal}}}};
    write_atomically(out, [&](const std::filesystem::path& tmp) { std::ofstream(tmp) << doc.dump(2) << "\n"; });
    if (!report.empty())
      write_atomically(report, [&](const std::filesystem::path& tmp) { std::ofstream(tmp) << provenance.str() << d.markdown(); });
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "diagnose: error: %s\n", e.what());
    return 1;
  }
}
