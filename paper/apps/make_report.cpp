// Assembles the report (paper/build/index.html and report.md) from the tables, figures and provenance.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "ballast/config.h"
#include "ballast/paper/report.h"
#include "ballast/version.h"

int main(int argc, char** argv) {
  CLI::App app{"Build the report page (index.html, report.md) with every table and figure, the data source, the "
               "parameters, the code version and the run time of each stage"};
  std::string tables = "paper/build/tables", figures = "paper/build/figures", out = "paper/build",
              config = "config/paper.json", profile;
  std::vector<std::string> provenance, sections;
  app.add_option("--tables", tables, "folder of table*.md")->capture_default_str();
  app.add_option("--figures", figures, "folder of fig*.png and their .json sidecars")->capture_default_str();
  app.add_option("--out", out, "folder for index.html and report.md")->capture_default_str();
  app.add_option("--config", config, "study configuration")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--profile", profile, "profile the results were made with");
  app.add_option("--provenance", provenance, "`flow --provenance` output (JSON) for the run time of each stage");
  app.add_option("--section", sections, "extra Markdown sections to append (e.g. the diagnosis)");
  CLI11_PARSE(app, argc, argv);
  try {
    ballast::paper::ReportInputs in;
    in.tables = tables;
    in.figures = figures;
    in.out = out;
    in.configuration = ballast::load_study(config, profile).resolved;
    in.profile = profile;
    in.code_version = ballast::code_version();
    std::vector<nlohmann::json> records;
    for (const auto& p : provenance) {
      std::ifstream f(p);
      nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
      if (j.is_discarded()) throw std::runtime_error(p + ": not valid JSON");
      // `flow --provenance` writes {"last_run": N, "records": [...]}.
      const nlohmann::json& list = j.contains("records") ? j["records"] : j;
      if (list.is_array()) records.insert(records.end(), list.begin(), list.end());
      else records.push_back(list);
    }
    in.stages = ballast::paper::stage_times(records);
    for (const auto& s : sections) in.extra_sections.emplace_back(s);
    ballast::paper::write_report(in);
  } catch (const std::exception& e) {
    std::cerr << "make-report: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
