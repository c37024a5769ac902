#pragma once
// Draws a FigureSpec with gnuplot into PNG and SVG, from results-schema recordings.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ballast/paper/figure_spec.h"
#include "ballast/recording.h"

namespace ballast::paper {

struct LoadedSeries {
  std::vector<std::filesystem::path> files;
  std::vector<Recording> recordings;
};

struct FigureData {
  std::vector<std::vector<LoadedSeries>> panels;  // [panel][series]
  bool any_surrogate() const;
};

// Expands each series' glob patterns (sorted, relative to `root`) and reads the recordings.
// Throws when a pattern matches nothing or a recording lacks a channel the panel plots.
FigureData load_figure_data(const FigureSpec& spec, const std::filesystem::path& root,
                            const std::string& spec_name);

// The gnuplot script that draws the figure to `output` with `terminal` ("pngcairo ..." or "svg ...");
// the curves are read from `data_file`, written by write_plot_data.
std::string gnuplot_script(const FigureSpec& spec, const FigureData& data, const std::string& terminal,
                           const std::string& output, const std::string& data_file);
void write_plot_data(const FigureSpec& spec, const FigureData& data, const std::filesystem::path& data_file);

// Makes a gnuplot script for a terminal ("pngcairo ...", "svg ...") and an output file.
using ScriptMaker = std::function<std::string(const std::string& terminal, const std::string& output)>;
// Runs gnuplot twice, writing <out>.png and <out>.svg atomically (scripts beside them as <out>.<ext>.gp).
void render_png_and_svg(const ScriptMaker& script, double width_in, double height_in,
                        const std::filesystem::path& out);

// Writes <out>.png, <out>.svg, <out>.dat, <out>.gp and <out>.json (inputs and the surrogate flag).
void draw_figure(const FigureSpec& spec, const FigureData& data, const std::filesystem::path& out);

// "{normal_load_kN} kN" -> "10 kN" from the recording's metadata.
std::string expand_label(const std::string& label, const Recording& r);

}  // namespace ballast::paper
