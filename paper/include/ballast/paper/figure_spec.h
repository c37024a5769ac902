#pragma once
// A figure described as data (paper/figures/*.json): panels of curves drawn from recordings.
// The builder knows no figure of the paper; each one is a spec file beside it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ballast::paper {

struct Axis {
  std::string channel;   // a channel of the recordings, e.g. "shear_path"
  double scale = 1;      // plotted value = scale * channel value (e.g. 1e3 for m -> mm)
  std::string label;
  std::optional<double> min, max;
};

struct Series {
  std::vector<std::string> files;  // glob patterns, relative to the working directory
  std::string label;               // may contain {normal_load_kN}, {repeat}, {ballast}, {source}
  std::string style = "lines";     // lines | points | linespoints
  bool each_file_labelled = false; // true: one legend entry per file, else the first only
  // "series": one colour for the series; "normal_load": one colour and legend entry per load.
  std::string colour_by = "series";
};

struct Panel {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
};

struct FigureSpec {
  std::string title;
  int columns = 1;
  double width = 8, height = 6;  // inches for the whole figure
  std::vector<Panel> panels;
};

// Throws std::runtime_error naming the spec file and the JSON path of the first problem.
FigureSpec parse_figure_spec(const nlohmann::json& j, const std::string& source);
FigureSpec load_figure_spec(const std::filesystem::path& file);

}  // namespace ballast::paper
