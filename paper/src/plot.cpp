#include "ballast/paper/plot.h"

#include <glob.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "ballast/atomic_file.h"

namespace ballast::paper {
namespace fs = std::filesystem;
namespace {

std::vector<fs::path> expand_glob(const std::string& pattern, const fs::path& root) {
  const std::string full = (root / pattern).string();
  glob_t g{};
  std::vector<fs::path> out;
  if (::glob(full.c_str(), 0, nullptr, &g) == 0)
    for (size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

bool FigureData::any_surrogate() const {
  for (const auto& p : panels)
    for (const auto& s : p)
      for (const auto& r : s.recordings)
        if (r.meta.is_surrogate()) return true;
  return false;
}

std::string expand_label(const std::string& label, const Recording& r) {
  std::string out = label;
  const auto replace = [&](const std::string& key, const std::string& value) {
    for (size_t at = out.find(key); at != std::string::npos; at = out.find(key, at + value.size()))
      out.replace(at, key.size(), value);
  };
  replace("{normal_load_kN}", number(r.meta.normal_load / 1e3));
  replace("{repeat}", std::to_string(r.meta.repeat));
  replace("{ballast}", r.meta.ballast);
  replace("{source}", to_string(r.meta.source));
  return out;
}

FigureData load_figure_data(const FigureSpec& spec, const fs::path& root, const std::string& spec_name) {
  FigureData data;
  for (size_t p = 0; p < spec.panels.size(); ++p) {
    const Panel& panel = spec.panels[p];
    auto& loaded_panel = data.panels.emplace_back();
    for (size_t s = 0; s < panel.series.size(); ++s) {
      LoadedSeries loaded;
      for (const std::string& pattern : panel.series[s].files) {
        auto files = expand_glob(pattern, root);
        if (files.empty())
          throw std::runtime_error(spec_name + ": /panels/" + std::to_string(p) + "/series/" + std::to_string(s) +
                                   ": no file matches '" + pattern + "'");
        for (auto& f : files) {
          Recording r = read_hdf5(f);
          for (const std::string& c : {panel.x.channel, panel.y.channel})
            if (!r.has(c)) throw std::runtime_error(f.string() + ": has no channel '" + c + "' (" + spec_name + ")");
          loaded.files.push_back(f);
          loaded.recordings.push_back(std::move(r));
        }
      }
      loaded_panel.push_back(std::move(loaded));
    }
  }
  return data;
}

void write_plot_data(const FigureSpec& spec, const FigureData& data, const fs::path& data_file) {
  std::ostringstream out;
  for (size_t p = 0; p < spec.panels.size(); ++p) {
    const Panel& panel = spec.panels[p];
    for (const LoadedSeries& s : data.panels[p])
      for (size_t f = 0; f < s.recordings.size(); ++f) {
        const auto& x = s.recordings[f].values(panel.x.channel);
        const auto& y = s.recordings[f].values(panel.y.channel);
        out << "# " << s.files[f].string() << "\n";
        for (size_t i = 0; i < x.size(); ++i)
          out << number(x[i] * panel.x.scale) << " " << number(y[i] * panel.y.scale) << "\n";
        out << "\n\n";  // gnuplot: a new index block
      }
  }
  write_text_atomically(data_file, out.str());
}

std::string gnuplot_script(const FigureSpec& spec, const FigureData& data, const std::string& terminal,
                           const std::string& output, const std::string& data_file) {
  std::ostringstream g;
  const int cols = spec.columns;
  const int rows = (static_cast<int>(spec.panels.size()) + cols - 1) / cols;
  std::string title = spec.title;
  if (data.any_surrogate()) title = "SURROGATE RECORDINGS (constructed, not measured) - " + title;
  g << "set terminal " << terminal << "\n"
    << "set output " << quote(output) << "\n"
    << "set grid\nset key top left font ',8'\n"
    << "set multiplot layout " << rows << "," << cols << " title " << quote(title) << " font ',10'\n";
  int block = 0;
  for (size_t p = 0; p < spec.panels.size(); ++p) {
    const Panel& panel = spec.panels[p];
    g << "set title " << quote(panel.title) << "\n"
      << "set xlabel " << quote(panel.x.label) << "\nset ylabel " << quote(panel.y.label) << "\n";
    const auto range = [&](const char* axis, const Axis& a) {
      g << "set " << axis << "range [" << (a.min ? number(*a.min) : "*") << ":" << (a.max ? number(*a.max) : "*")
        << "]\n";
    };
    range("x", panel.x);
    range("y", panel.y);
    std::vector<std::string> plots;
    int colour = 0;
    for (size_t s = 0; s < panel.series.size(); ++s) {
      const Series& spec_series = panel.series[s];
      const LoadedSeries& loaded = data.panels[p][s];
      std::vector<double> loads_seen;
      ++colour;
      for (size_t f = 0; f < loaded.recordings.size(); ++f, ++block) {
        const Recording& r = loaded.recordings[f];
        bool first_of_group = f == 0;
        int lc = colour;
        if (spec_series.colour_by == "normal_load") {
          auto it = std::find(loads_seen.begin(), loads_seen.end(), r.meta.normal_load);
          first_of_group = it == loads_seen.end();
          if (first_of_group) loads_seen.push_back(r.meta.normal_load);
          lc = colour + static_cast<int>(std::find(loads_seen.begin(), loads_seen.end(), r.meta.normal_load) -
                                         loads_seen.begin());
        }
        std::string label;
        if (first_of_group || spec_series.each_file_labelled) {
          label = expand_label(spec_series.label, r);
          if (r.meta.is_surrogate() && !label.empty()) label += " (surrogate)";
        }
        std::ostringstream one;
        one << quote(data_file) << " index " << block << " using 1:2 with " << spec_series.style << " lc " << lc
            << (label.empty() ? " notitle" : " title " + quote(label));
        plots.push_back(one.str());
      }
      if (spec_series.colour_by == "normal_load") colour += static_cast<int>(loads_seen.size()) - 1;
    }
    g << "plot ";
    for (size_t i = 0; i < plots.size(); ++i) g << (i ? ", \\\n     " : "") << plots[i];
    g << "\n";
  }
  g << "unset multiplot\nset output\n";
  return g.str();
}

void render_png_and_svg(const ScriptMaker& script, double width_in, double height_in, const fs::path& out) {
  const std::string size_in = number(width_in) + "in," + number(height_in) + "in";
  const std::string size_px = number(width_in * 100) + "," + number(height_in * 100);
  struct Target {
    std::string ext, terminal;
  };
  for (const Target& t : {Target{"png", "pngcairo size " + size_in + " font 'sans,9'"},
                          Target{"svg", "svg size " + size_px + " dynamic font 'sans,9'"}}) {
    const fs::path final_path = fs::path(out.string() + "." + t.ext);
    write_atomically(final_path, [&](const fs::path& tmp) {
      const fs::path gp = fs::path(out.string() + "." + t.ext + ".gp");
      write_text_atomically(gp, script(t.terminal, tmp.string()));
      const std::string cmd = "gnuplot " + quote(gp.string()) + " 2>&1";
      FILE* pipe = ::popen(cmd.c_str(), "r");
      if (!pipe) throw std::runtime_error("cannot run gnuplot (is it installed? scripts/setup installs it)");
      std::string messages;
      char buf[512];
      while (std::fgets(buf, sizeof buf, pipe)) messages += buf;
      const int status = ::pclose(pipe);
      if (status != 0 || !fs::exists(tmp) || fs::file_size(tmp) == 0)
        throw std::runtime_error("gnuplot failed on " + gp.string() + ":\n" + messages);
    });
  }
}

void draw_figure(const FigureSpec& spec, const FigureData& data, const fs::path& out) {
  const fs::path dat = fs::path(out.string() + ".dat");
  write_plot_data(spec, data, dat);
  render_png_and_svg(
      [&](const std::string& terminal, const std::string& output) {
        return gnuplot_script(spec, data, terminal, output, dat.string());
      },
      spec.width, spec.height, out);
  nlohmann::json sidecar = {{"title", spec.title}, {"surrogate", data.any_surrogate()}, {"inputs", nlohmann::json::array()}};
  for (const auto& p : data.panels)
    for (const auto& s : p)
      for (const auto& f : s.files) sidecar["inputs"].push_back(f.string());
  write_text_atomically(fs::path(out.string() + ".json"), sidecar.dump(2) + "\n");
}

}  // namespace ballast::paper
