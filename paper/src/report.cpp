#include "ballast/paper/report.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ballast/atomic_file.h"
#include "ballast/paper/markdown.h"

namespace ballast::paper {
namespace fs = std::filesystem;
namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": cannot read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> sorted_files(const fs::path& dir, const std::string& prefix, const std::string& ext) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": no such folder");
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with(prefix) && e.path().extension() == ext) out.push_back(e.path());
  }
  // fig10 after fig9: order by the number in the name, then by name.
  std::sort(out.begin(), out.end(), [&](const fs::path& a, const fs::path& b) {
    const auto num = [&](const fs::path& p) { return std::atoi(p.stem().string().c_str() + prefix.size()); };
    return num(a) != num(b) ? num(a) < num(b) : a < b;
  });
  return out;
}

std::string seconds(double s) {
  char buf[32];
  if (s < 120) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  return buf;
}

}  // namespace

std::vector<StageTime> stage_times(const std::vector<nlohmann::json>& records) {
  std::vector<StageTime> out;
  for (const auto& r : records) {
    if (!r.contains("rule") || !r["rule"].is_string() || !r.contains("wall_s")) continue;
    const std::string rule = r["rule"].get<std::string>();
    auto it = std::find_if(out.begin(), out.end(), [&](const StageTime& s) { return s.rule == rule; });
    if (it == out.end()) it = out.insert(out.end(), StageTime{rule, 0, 0});
    it->jobs += 1;
    it->wall_seconds += r["wall_s"].get<double>();
  }
  return out;
}

std::string build_report_markdown(const ReportInputs& in) {
  std::ostringstream md;
  bool surrogate = false;
  std::ostringstream figures;
  for (const fs::path& sidecar : sorted_files(in.figures, "fig", ".json")) {
    const nlohmann::json j = nlohmann::json::parse(read_text(sidecar));
    const fs::path png = fs::path(sidecar).replace_extension(".png");
    const fs::path svg = fs::path(sidecar).replace_extension(".svg");
    if (!fs::exists(png) || fs::file_size(png) == 0)
      throw std::runtime_error(png.string() + ": figure missing or empty");
    const bool s = j.value("surrogate", false);
    surrogate |= s;
    const std::string rel_png = fs::relative(png, in.out).string(), rel_svg = fs::relative(svg, in.out).string();
    figures << "### " << j.value("title", sidecar.stem().string()) << (s ? " (surrogate recordings)" : "") << "\n\n"
            << "![" << sidecar.stem().string() << "](" << rel_png << ")\n\n"
            << (fs::exists(svg) ? "[SVG](" + rel_svg + ")\n\n" : "");
  }
  std::ostringstream tables;
  for (const fs::path& t : sorted_files(in.tables, "table", ".md")) {
    const std::string text = read_text(t);
    surrogate |= text.find("SURROGATE") != std::string::npos;
    tables << text << "\n";
  }

  md << "# Reproduction of Suhr, Marschnig & Six (2018)\n\n"
     << "Comparison of two different types of railway ballast in compression and direct shear tests: experimental "
        "results and DEM model validation. Granular Matter 20:70, doi "
        "[10.1007/s10035-018-0843-9](https://doi.org/10.1007/s10035-018-0843-9).\n\n";
  if (surrogate)
    md << "> **SURROGATE RECORDINGS.** The measured data (Zenodo record 1423742) could not be fetched, so every "
          "'experimental' curve, median and metric in this report comes from surrogate recordings constructed to "
          "match the paper's published numbers. They test the pipeline; they are not measurements.\n\n";
  md << "Profile: **" << (in.profile.empty() ? "full" : in.profile) << "**. Code version: `" << in.code_version
     << "`.\n\n";
  if (!in.profile.empty() && in.profile != "full")
    md << "> The '" << in.profile << "' profile runs a reduced box with fewer clumps: a smoke test of the whole "
          "workflow, not the paper's scale.\n\n";
  md << "## Tables\n\n" << tables.str() << "## Figures\n\n" << figures.str();
  for (const auto& section : in.extra_sections) md << read_text(section) << "\n";
  if (!in.stages.empty()) {
    md << "## Run time of each stage\n\n| stage | jobs | wall time |\n|---|---:|---:|\n";
    double total = 0;
    for (const auto& s : in.stages) {
      md << "| " << s.rule << " | " << s.jobs << " | " << seconds(s.wall_seconds) << " |\n";
      total += s.wall_seconds;
    }
    md << "| all (sum over jobs) | | " << seconds(total) << " |\n\n";
  }
  md << "## Parameters\n\n```\n" << in.configuration.dump(2) << "\n```\n";
  return md.str();
}

void write_report(const ReportInputs& in) {
  const std::string md = build_report_markdown(in);
  write_text_atomically(in.out / "report.md", md);
  write_text_atomically(in.out / "index.html", markdown_to_html(md, "Reproduction of Suhr, Marschnig & Six (2018)"));
}

}  // namespace ballast::paper
