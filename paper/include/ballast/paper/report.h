#pragma once
// The report: every table and figure, the data source (with a banner for surrogate recordings), the
// parameters, the code version and the run time of each workflow stage, as Markdown and HTML.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ballast::paper {

struct StageTime {
  std::string rule;
  int jobs = 0;
  double wall_seconds = 0;
};

struct ReportInputs {
  std::filesystem::path tables;    // table*.md
  std::filesystem::path figures;   // fig*.png with fig*.json sidecars (plot-figure)
  std::filesystem::path out;       // where report.md and index.html go
  nlohmann::json configuration;    // the resolved study configuration
  std::string profile;
  std::string code_version;
  std::vector<StageTime> stages;   // may be empty
  std::vector<std::filesystem::path> extra_sections;  // Markdown files appended as they are
};

// Builds report.md; throws when a figure or table it would reference does not exist.
std::string build_report_markdown(const ReportInputs& in);
// Writes report.md and index.html into in.out.
void write_report(const ReportInputs& in);

// Wall time per rule from the task runner's provenance records (`flow --provenance`: objects with
// "rule" and "wall_s"), in the order the rules first appear.
std::vector<StageTime> stage_times(const std::vector<nlohmann::json>& records);

}  // namespace ballast::paper
