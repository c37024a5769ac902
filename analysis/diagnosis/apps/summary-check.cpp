// Would the paper's summary checks (B, psi, phi) see what was planted in concealed recordings? The
// planted folder's recordings against unplanted ones of the same programme (a null case's, or
// make-concealed without --mechanism on the same seeds): issue 11, item 6, asks for plants that
// these checks cannot see.
#include <cstdio>
#include <fstream>

#include <CLI/CLI.hpp>

#include "ballast/analysis/diagnosis/concealed.h"
#include "ballast/analysis/diagnosis/summary_check.h"
#include "ballast/atomic_file.h"
#include "study_options.h"

using namespace ballast;
using namespace ballast::analysis::diagnosis;

int main(int argc, char** argv) {
  CLI::App app{"Whether B, psi and phi of concealed recordings lie inside the range of unplanted ones (the paper's "
               "summary checks); exit 0 when hidden, 2 when visible."};
  StudyOptions study_options;
  study_options.profile = "quick";
  std::string planted, unplanted, json;
  study_options.add_to(app);
  app.add_option("--planted", planted, "folder of .h5 recordings with the mechanism planted")->required();
  app.add_option("--unplanted", unplanted, "folder of .h5 recordings of the same programme without it")->required();
  app.add_option("--json", json, "file for the metrics as JSON");
  CLI11_PARSE(app, argc, argv);
  try {
    const Study study = study_options.load();
    const SummaryCheck check =
        summary_check(read_recordings(planted), read_recordings(unplanted), feature_settings(study));
    std::printf("| metric | planted mean | unplanted range | inside |\n|---|---|---|---|\n");
    for (const SummaryMetric& m : check.metrics)
      std::printf("| %s | %.4g %s | %.4g-%.4g | %s |\n", m.key.c_str(), m.planted_mean * m.to_unit, m.unit.c_str(),
                  m.unplanted_min * m.to_unit, m.unplanted_max * m.to_unit, m.inside() ? "yes" : "**no**");
    std::printf("\n%s\n", check.words().c_str());
    if (!json.empty())
      write_atomically(json, [&](const std::filesystem::path& tmp) { std::ofstream(tmp) << check.to_json().dump(2) << "\n"; });
    return check.hidden() ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "summary-check: error: %s\n", e.what());
    return 1;
  }
}
