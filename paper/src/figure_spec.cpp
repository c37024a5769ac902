#include "ballast/paper/figure_spec.h"

#include <fstream>
#include <stdexcept>

namespace ballast::paper {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& path, const std::string& what) {
  throw std::runtime_error(source + ": " + path + ": " + what);
}

std::string string_at(const nlohmann::json& j, const char* key, const std::string& source, const std::string& path,
                      bool required = true) {
  if (!j.contains(key)) {
    if (required) fail(source, path + "/" + key, "missing required key");
    return {};
  }
  if (!j[key].is_string()) fail(source, path + "/" + key, "expected a string");
  return j[key].get<std::string>();
}

void check_keys(const nlohmann::json& j, std::initializer_list<const char*> known, const std::string& source,
                const std::string& path) {
  if (!j.is_object()) fail(source, path, "expected an object");
  for (const auto& [k, v] : j.items()) {
    bool ok = k.starts_with("_");
    for (const char* n : known) ok = ok || k == n;
    if (!ok) fail(source, path + "/" + k, "unknown key");
  }
}

Axis parse_axis(const nlohmann::json& j, const std::string& source, const std::string& path) {
  check_keys(j, {"channel", "scale", "label", "min", "max"}, source, path);
  Axis a;
  a.channel = string_at(j, "channel", source, path);
  a.label = string_at(j, "label", source, path);
  if (j.contains("scale")) {
    if (!j["scale"].is_number()) fail(source, path + "/scale", "expected a number");
    a.scale = j["scale"].get<double>();
  }
  for (const char* k : {"min", "max"}) {
    if (!j.contains(k)) continue;
    if (!j[k].is_number()) fail(source, path + "/" + k, "expected a number");
    (std::string(k) == "min" ? a.min : a.max) = j[k].get<double>();
  }
  return a;
}

Series parse_series(const nlohmann::json& j, const std::string& source, const std::string& path) {
  check_keys(j, {"files", "label", "style", "each_file_labelled", "colour_by"}, source, path);
  Series s;
  const auto& f = j.contains("files") ? j["files"] : nlohmann::json();
  if (f.is_string()) s.files.push_back(f.get<std::string>());
  else if (f.is_array() && !f.empty())
    for (size_t i = 0; i < f.size(); ++i) {
      if (!f[i].is_string()) fail(source, path + "/files/" + std::to_string(i), "expected a string");
      s.files.push_back(f[i].get<std::string>());
    }
  else fail(source, path + "/files", "expected a glob pattern or a non-empty array of them");
  s.label = string_at(j, "label", source, path, false);
  if (j.contains("style")) {
    s.style = string_at(j, "style", source, path);
    if (s.style != "lines" && s.style != "points" && s.style != "linespoints")
      fail(source, path + "/style", "expected lines, points or linespoints");
  }
  if (j.contains("colour_by")) {
    s.colour_by = string_at(j, "colour_by", source, path);
    if (s.colour_by != "series" && s.colour_by != "normal_load")
      fail(source, path + "/colour_by", "expected series or normal_load");
  }
  if (j.contains("each_file_labelled")) {
    if (!j["each_file_labelled"].is_boolean()) fail(source, path + "/each_file_labelled", "expected true or false");
    s.each_file_labelled = j["each_file_labelled"].get<bool>();
  }
  return s;
}

}  // namespace

FigureSpec parse_figure_spec(const nlohmann::json& j, const std::string& source) {
  check_keys(j, {"title", "columns", "width", "height", "panels"}, source, "");
  FigureSpec f;
  f.title = string_at(j, "title", source, "");
  if (j.contains("columns")) {
    if (!j["columns"].is_number_integer() || j["columns"].get<int>() < 1) fail(source, "/columns", "expected an integer >= 1");
    f.columns = j["columns"].get<int>();
  }
  for (const char* k : {"width", "height"}) {
    if (!j.contains(k)) continue;
    if (!j[k].is_number() || j[k].get<double>() <= 0) fail(source, std::string("/") + k, "expected a positive number");
    (std::string(k) == "width" ? f.width : f.height) = j[k].get<double>();
  }
  if (!j.contains("panels") || !j["panels"].is_array() || j["panels"].empty())
    fail(source, "/panels", "expected a non-empty array");
  for (size_t p = 0; p < j["panels"].size(); ++p) {
    const std::string path = "/panels/" + std::to_string(p);
    const auto& pj = j["panels"][p];
    check_keys(pj, {"title", "x", "y", "series"}, source, path);
    Panel panel;
    panel.title = string_at(pj, "title", source, path, false);
    if (!pj.contains("x") || !pj.contains("y")) fail(source, path, "a panel needs x and y");
    panel.x = parse_axis(pj["x"], source, path + "/x");
    panel.y = parse_axis(pj["y"], source, path + "/y");
    if (!pj.contains("series") || !pj["series"].is_array() || pj["series"].empty())
      fail(source, path + "/series", "expected a non-empty array");
    for (size_t s = 0; s < pj["series"].size(); ++s)
      panel.series.push_back(parse_series(pj["series"][s], source, path + "/series/" + std::to_string(s)));
    f.panels.push_back(std::move(panel));
  }
  return f;
}

FigureSpec load_figure_spec(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw std::runtime_error(file.string() + ": not valid JSON");
  return parse_figure_spec(j, file.string());
}

}  // namespace ballast::paper
