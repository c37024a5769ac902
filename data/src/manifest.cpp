#include "ballast/data/manifest.h"

#include <charconv>
#include <fstream>

#include "ballast/data/error.h"

namespace ballast::data {

namespace {

constexpr std::pair<Quantity, const char*> kQuantityNames[] = {
    {Quantity::time, "time"},           {Quantity::normal_force, "normal_force"},
    {Quantity::shear_force, "shear_force"}, {Quantity::shear_path, "shear_path"},
    {Quantity::vertical_path, "vertical_path"}, {Quantity::sensor_1, "sensor_1"},
    {Quantity::sensor_2, "sensor_2"},   {Quantity::sensor_3, "sensor_3"},
    {Quantity::sensor_4, "sensor_4"},
};

class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw DataError(file_.string() + ": " + (path.empty() ? "/" : path) + ": " + what);
  }
  const nlohmann::json& member(const nlohmann::json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object() || !obj.contains(key)) fail(path, std::string("missing key '") + key + "'");
    return obj[key];
  }
  std::string string(const nlohmann::json& obj, const std::string& path, const char* key) const {
    const auto& v = member(obj, path, key);
    if (!v.is_string()) fail(path + "/" + key, "expected a string");
    return v;
  }
  std::string optional_string(const nlohmann::json& obj, const std::string& path, const char* key) const {
    return obj.contains(key) ? string(obj, path, key) : std::string();
  }
  double number(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number");
    return v.get<double>();
  }
  // A force as a number of newtons or a string such as "10 kN".
  double force(const nlohmann::json& v, const std::string& path) const {
    if (v.is_number()) return v.get<double>();
    if (!v.is_string()) fail(path, "expected a force such as \"10 kN\"");
    const std::string text = v;
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    std::string unit(end, text.data() + text.size());
    unit.erase(0, unit.find_first_not_of(' '));
    const auto factor = si_factor(unit, Dimension::force);
    if (ec != std::errc() || !factor) fail(path, "expected a force such as \"10 kN\", got \"" + text + "\"");
    return value * *factor;
  }

  Quantity quantity(const std::string& name, const std::string& path) const {
    for (auto [q, n] : kQuantityNames)
      if (name == n) return q;
    fail(path, "unknown quantity '" + name + "'; expected time, normal_force, shear_force, shear_path, "
               "vertical_path or sensor_1..sensor_4");
  }

  ColumnSpec column(const nlohmann::json& j, const std::string& path) const {
    ColumnSpec c;
    if (j.contains("index")) {
      const auto& i = j["index"];
      if (!i.is_number_unsigned() || i.get<std::size_t>() == 0) fail(path + "/index", "expected a positive integer");
      c.index = i.get<std::size_t>();
    } else {
      const auto& h = member(j, path, "header");
      if (h.is_string()) {
        c.headers.push_back(h);
      } else if (h.is_array() && !h.empty()) {
        for (std::size_t k = 0; k < h.size(); ++k) {
          if (!h[k].is_string()) fail(path + "/header/" + std::to_string(k), "expected a string");
          c.headers.push_back(h[k]);
        }
      } else {
        fail(path + "/header", "expected a header name or a non-empty list of names");
      }
    }
    c.quantity = quantity(string(j, path, "quantity"), path + "/quantity");
    c.unit = optional_string(j, path, "unit");
    if (!c.unit.empty() && !si_factor(c.unit, dimension_of(c.quantity)))
      fail(path + "/unit", "unknown unit '" + c.unit + "' for " + to_string(c.quantity));
    if (j.contains("scale")) c.scale = number(j["scale"], path + "/scale");
    return c;
  }

  ManifestFile file_entry(const nlohmann::json& j, const std::string& path, const Manifest& m) const {
    ManifestFile f;
    f.path = string(j, path, "path");
    try {
      f.source = source_from_string(string(j, path, "source"));
      f.test_kind = test_kind_from_string(string(j, path, "test_kind"));
    } catch (const SchemaError& e) {
      fail(path, e.what());
    }
    f.ballast = string(j, path, "ballast");
    if (j.contains("normal_load")) f.normal_load = force(j["normal_load"], path + "/normal_load");
    if (f.test_kind == TestKind::shear && f.normal_load <= 0)
      fail(path + "/normal_load", "a shear test needs a positive normal load");
    const auto& r = member(j, path, "repeat");
    if (!r.is_number_integer() || r.get<int>() < 1) fail(path + "/repeat", "expected a positive integer");
    f.repeat = r.get<int>();
    f.layout = string(j, path, "layout");
    if (!m.layouts.contains(f.layout)) fail(path + "/layout", "no layout named '" + f.layout + "' under /layouts");
    f.note = optional_string(j, path, "note");
    return f;
  }

 private:
  std::filesystem::path file_;
};

}  // namespace

std::string to_string(Quantity q) {
  for (auto [quantity, name] : kQuantityNames)
    if (quantity == q) return name;
  return "?";
}

Dimension dimension_of(Quantity q) {
  switch (q) {
    case Quantity::time: return Dimension::time;
    case Quantity::normal_force:
    case Quantity::shear_force: return Dimension::force;
    default: return Dimension::length;
  }
}

const Layout& Manifest::layout(const std::string& name) const {
  const auto it = layouts.find(name);
  if (it == layouts.end()) throw DataError(file.string() + ": no layout named '" + name + "'");
  return it->second;
}

Manifest parse_manifest(const nlohmann::json& doc, const std::filesystem::path& file) {
  const Reader r(file);
  if (!doc.is_object()) r.fail("", "expected a JSON object");
  if (r.string(doc, "", "schema") != "ballast-data-manifest") r.fail("/schema", "expected \"ballast-data-manifest\"");
  const auto& version = r.member(doc, "", "version");
  if (version != 1) r.fail("/version", "expected 1");
  Manifest m;
  m.file = file;
  m.root_relative = doc.contains("root") ? r.string(doc, "", "root") : ".";
  m.root = (file.parent_path() / m.root_relative).lexically_normal();
  if (m.root.has_parent_path() && m.root.filename().empty()) m.root = m.root.parent_path();  // "dir/" -> "dir"

  const auto& positions = r.member(doc, "", "sensor_positions");
  if (!positions.is_array() || positions.size() != 4) r.fail("/sensor_positions", "expected four [x, y] pairs in metres");
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string p = "/sensor_positions/" + std::to_string(i);
    if (!positions[i].is_array() || positions[i].size() != 2) r.fail(p, "expected [x, y] in metres");
    m.sensor_positions[i] = {r.number(positions[i][0], p + "/0"), r.number(positions[i][1], p + "/1")};
  }

  const auto& layouts = r.member(doc, "", "layouts");
  if (!layouts.is_object()) r.fail("/layouts", "expected an object of named layouts");
  for (const auto& [name, layout] : layouts.items()) {
    const std::string p = "/layouts/" + name;
    const auto& columns = r.member(layout, p, "columns");
    if (!columns.is_array() || columns.empty()) r.fail(p + "/columns", "expected a non-empty list");
    Layout l{name, {}};
    for (std::size_t i = 0; i < columns.size(); ++i)
      l.columns.push_back(r.column(columns[i], p + "/columns/" + std::to_string(i)));
    m.layouts.emplace(name, std::move(l));
  }

  const auto& files = r.member(doc, "", "files");
  if (!files.is_array()) r.fail("/files", "expected a list");
  for (std::size_t i = 0; i < files.size(); ++i) m.files.push_back(r.file_entry(files[i], "/files/" + std::to_string(i), m));
  return m;
}

Manifest load_manifest(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw DataError(file.string() + ": cannot open the manifest");
  try {
    return parse_manifest(nlohmann::json::parse(in), file);
  } catch (const nlohmann::json::parse_error& e) {
    throw DataError(file.string() + ": not valid JSON: " + e.what());
  }
}

nlohmann::json to_json(const Manifest& m) {
  nlohmann::json doc = {{"schema", "ballast-data-manifest"}, {"version", 1}, {"root", m.root_relative.string()}};
  doc["sensor_positions"] = nlohmann::json::array();
  for (const auto& p : m.sensor_positions) doc["sensor_positions"].push_back({p[0], p[1]});
  doc["layouts"] = nlohmann::json::object();
  for (const auto& [name, layout] : m.layouts) {
    nlohmann::json columns = nlohmann::json::array();
    for (const ColumnSpec& c : layout.columns) {
      nlohmann::json j;
      if (c.index) j["index"] = *c.index;
      else j["header"] = c.headers.size() == 1 ? nlohmann::json(c.headers[0]) : nlohmann::json(c.headers);
      j["quantity"] = to_string(c.quantity);
      if (!c.unit.empty()) j["unit"] = c.unit;
      if (c.scale != 1.0) j["scale"] = c.scale;
      columns.push_back(j);
    }
    doc["layouts"][name] = {{"columns", columns}};
  }
  doc["files"] = nlohmann::json::array();
  for (const ManifestFile& f : m.files) {
    nlohmann::json j = {{"path", f.path.generic_string()}, {"source", to_string(f.source)}, {"ballast", f.ballast},
                        {"test_kind", to_string(f.test_kind)}, {"repeat", f.repeat}, {"layout", f.layout}};
    if (f.normal_load > 0) j["normal_load"] = f.normal_load;
    if (!f.note.empty()) j["note"] = f.note;
    doc["files"].push_back(j);
  }
  return doc;
}

}  // namespace ballast::data
