#include "ballast/data/parse_recording.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "ballast/data/error.h"

namespace ballast::data {

namespace {

std::string join_headers(const TextTable& t) {
  std::string s;
  for (const auto& c : t.columns) s += (s.empty() ? "'" : ", '") + c.header + "'";
  return s;
}

struct Located {
  const TextColumn* column;
  std::vector<double> si;  // values in SI, scaled
};

Located locate(const TextTable& t, const ColumnSpec& spec) {
  const TextColumn* col = nullptr;
  std::string wanted;
  if (spec.index) {
    if (*spec.index <= t.columns.size()) col = &t.columns[*spec.index - 1];
    wanted = "number " + std::to_string(*spec.index);
  } else {
    for (const auto& h : spec.headers) {
      if (!col) col = t.find(h);
      wanted += (wanted.empty() ? "'" : " or '") + h + "'";
    }
  }
  const std::size_t line = t.header_line ? t.header_line : (t.row_lines.empty() ? 1 : t.row_lines.front());
  if (!col)
    throw ParseError(t.file, line, 0,
                     "missing column " + wanted + " for " + to_string(spec.quantity) + "; the file has " + join_headers(t));
  const Dimension d = dimension_of(spec.quantity);
  const std::size_t unit_line = t.unit_line ? t.unit_line : line;
  if (!col->unit.empty() && !si_factor(col->unit, d)) {
    std::string known;
    for (const auto& u : known_units(d)) known += (known.empty() ? "" : ", ") + u;
    throw ParseError(t.file, unit_line, col->index,
                     "unknown unit '" + col->unit + "' in column '" + col->header + "' for " + to_string(spec.quantity) +
                         "; expected one of " + known);
  }
  if (!col->unit.empty() && !spec.unit.empty() && *si_factor(col->unit, d) != *si_factor(spec.unit, d))
    throw ParseError(t.file, unit_line, col->index,
                     "column '" + col->header + "' is in " + col->unit + " but the manifest says " + spec.unit);
  const std::string unit = col->unit.empty() ? spec.unit : col->unit;
  if (unit.empty())
    throw ParseError(t.file, line, col->index,
                     "column '" + col->header + "' has no unit; give one in the manifest layout");
  const double factor = *si_factor(unit, d) * spec.scale;
  Located out{col, col->values};
  for (double& v : out.si) v *= factor;
  return out;
}

void require_increasing_time(const TextTable& t, const Located& time) {
  for (std::size_t i = 1; i < time.si.size(); ++i)
    if (!(time.si[i] > time.si[i - 1]))
      throw ParseError(t.file, t.row_lines[i], time.column->index,
                       "time " + std::to_string(time.column->values[i]) + " does not increase (previous row: " +
                           std::to_string(time.column->values[i - 1]) + ")");
}

nlohmann::json metadata_json(const TextTable& t) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : t.metadata) j[k] = v;
  return j;
}

}  // namespace

SensorPlane::SensorPlane(const std::array<std::array<double, 2>, 4>& p) {
  // Normal equations of z = a + b x + c y; invert the 3x3 once.
  double m[3][3] = {};
  for (const auto& xy : p) {
    const double row[3] = {1, xy[0], xy[1]};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] += row[i] * row[j];
  }
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (std::abs(det) < 1e-18) throw DataError("sensor positions are collinear; the plate tilt is undefined");
  double inv[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      inv[i][j] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
    }
  for (int k = 0; k < 4; ++k) {
    const double row[3] = {1, p[k][0], p[k][1]};
    for (int s = 0; s < 2; ++s)
      slope_weights_[s][k] = inv[s + 1][0] * row[0] + inv[s + 1][1] * row[1] + inv[s + 1][2] * row[2];
  }
}

PlaneFit SensorPlane::fit(const std::array<double, 4>& z) const {
  double b = 0, c = 0;
  for (int k = 0; k < 4; ++k) b += slope_weights_[0][k] * z[k], c += slope_weights_[1][k] * z[k];
  return {(z[0] + z[1] + z[2] + z[3]) / 4, std::atan(std::hypot(b, c))};
}

Recording to_recording(const TextTable& t, const ManifestFile& entry, const Manifest& manifest) {
  const Layout& layout = manifest.layout(entry.layout);
  std::map<Quantity, Located> found;
  for (const ColumnSpec& spec : layout.columns) found.emplace(spec.quantity, locate(t, spec));

  const std::size_t first_line = t.header_line ? t.header_line : 1;
  auto need = [&](Quantity q) -> const Located& {
    const auto it = found.find(q);
    if (it == found.end())
      throw ParseError(t.file, first_line, 0,
                       "layout '" + layout.name + "' maps no column to " + to_string(q) + ", which a " +
                           to_string(entry.test_kind) + " test needs");
    return it->second;
  };
  if (t.rows() < 2) throw ParseError(t.file, t.row_lines.empty() ? first_line : t.row_lines.back(), 0, "fewer than two data rows");

  const std::string flag = t.metadata.contains("source") ? t.metadata.at("source") : "";
  if (flag == "surrogate" && entry.source != Source::surrogate)
    throw ParseError(t.file, 1, 0, "the file says 'source: surrogate' but the manifest lists it as " + to_string(entry.source));
  if (entry.source == Source::surrogate && flag != "surrogate")
    throw ParseError(t.file, 1, 0, "the manifest lists a surrogate, but the file has no '# source: surrogate' line");

  Recording rec;
  rec.meta.source = entry.source;
  rec.meta.ballast = entry.ballast;
  rec.meta.test_kind = entry.test_kind;
  rec.meta.normal_load = entry.normal_load;
  rec.meta.repeat = entry.repeat;
  if (t.metadata.contains("seed")) {
    const std::string& seed = t.metadata.at("seed");
    const auto [end, ec] = std::from_chars(seed.data(), seed.data() + seed.size(), rec.meta.seed);
    if (ec != std::errc() || end != seed.data() + seed.size())
      throw ParseError(t.file, 1, 0, "'# seed: " + seed + "' is not a non-negative integer");
  }
  rec.meta.note = entry.note;
  if (t.metadata.contains("note")) rec.meta.note += (rec.meta.note.empty() ? "" : "; ") + t.metadata.at("note");
  rec.meta.parameters = {{"file", entry.path.generic_string()}, {"encoding", t.encoding},
                         {"file_metadata", metadata_json(t)}};

  const Located& time = need(Quantity::time);
  require_increasing_time(t, time);
  rec.set(channel::time, "s", time.si);
  rec.set(channel::normal_force, "N", need(Quantity::normal_force).si);
  if (entry.test_kind == TestKind::shear) {
    rec.set(channel::shear_path, "m", need(Quantity::shear_path).si);
    rec.set(channel::shear_force, "N", need(Quantity::shear_force).si);
  }

  const Quantity sensors[4] = {Quantity::sensor_1, Quantity::sensor_2, Quantity::sensor_3, Quantity::sensor_4};
  const auto sensor_count = std::count_if(std::begin(sensors), std::end(sensors), [&](Quantity q) { return found.contains(q); });
  if (sensor_count == 4) {
    const SensorPlane plane(manifest.sensor_positions);
    std::vector<double> path(t.rows()), tilt(t.rows());
    for (std::size_t i = 0; i < t.rows(); ++i) {
      const PlaneFit f = plane.fit({found.at(sensors[0]).si[i], found.at(sensors[1]).si[i],
                                    found.at(sensors[2]).si[i], found.at(sensors[3]).si[i]});
      path[i] = f.mean;
      tilt[i] = f.tilt;
    }
    rec.set(channel::vertical_path, "m", std::move(path));
    rec.set(channel::plate_tilt, "rad", std::move(tilt));
  } else if (sensor_count == 0) {
    rec.set(channel::vertical_path, "m", need(Quantity::vertical_path).si);
  } else {
    throw ParseError(t.file, first_line, 0,
                     "layout '" + layout.name + "' maps " + std::to_string(sensor_count) +
                         " position sensors; expected all four (sensor_1..sensor_4) or none");
  }
  return rec;
}

Recording parse_recording(const ManifestFile& entry, const Manifest& manifest) {
  return to_recording(read_text_table(manifest.root / entry.path), entry, manifest);
}

}  // namespace ballast::data
