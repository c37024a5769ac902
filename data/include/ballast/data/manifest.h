#pragma once
// data/manifest.json: which file is which test, and which column is which quantity. Once the real
// Zenodo files are seen only this file changes. Layout:
//   {"schema": "ballast-data-manifest", "version": 1,
//    "root": ".",                                  // file paths are relative to this (relative to the manifest)
//    "sensor_positions": [[x, y], x4] in metres,   // plate-centred, for the plate tilt
//    "layouts": {"<name>": {"columns": [{"header": "Kraft" | ["Kraft", "Normalkraft"] | "index": 2,
//                                        "quantity": "normal_force", "unit": "kN", "scale": 1}]}},
//    "files": [{"path": "...", "source": "experiment" | "surrogate", "ballast": "calcite",
//               "test_kind": "compression" | "shear", "normal_load": "10 kN", "repeat": 1,
//               "layout": "<name>", "note": "..."}]}
// Quantities: time, normal_force, shear_force, shear_path, vertical_path, sensor_1 .. sensor_4.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/recording.h"
#include "ballast/data/units.h"

namespace ballast::data {

enum class Quantity { time, normal_force, shear_force, shear_path, vertical_path, sensor_1, sensor_2, sensor_3, sensor_4 };
std::string to_string(Quantity q);
Dimension dimension_of(Quantity q);

struct ColumnSpec {
  std::vector<std::string> headers;  // any of these names; empty when `index` is used
  std::optional<std::size_t> index;  // 1-based position, for files without a header
  Quantity quantity = Quantity::time;
  std::string unit;                  // empty: take the unit from the file's header
  double scale = 1.0;                // e.g. -1 for sensors that count upwards
};

struct Layout {
  std::string name;
  std::vector<ColumnSpec> columns;
};

struct ManifestFile {
  std::filesystem::path path;        // relative to Manifest::root
  Source source = Source::experiment;
  std::string ballast;
  TestKind test_kind = TestKind::compression;
  double normal_load = 0;            // N
  int repeat = 0;
  std::string layout;
  std::string note;
};

struct Manifest {
  std::filesystem::path file;            // where it was read from
  std::filesystem::path root_relative;   // as written: relative to the manifest's directory
  std::filesystem::path root;            // file's directory / root_relative
  std::array<std::array<double, 2>, 4> sensor_positions{};  // m
  std::map<std::string, Layout> layouts;
  std::vector<ManifestFile> files;

  const Layout& layout(const std::string& name) const;  // throws DataError
};

// Throws DataError naming the manifest file and the JSON path of the offending value.
Manifest parse_manifest(const nlohmann::json& doc, const std::filesystem::path& file);
Manifest load_manifest(const std::filesystem::path& file);
nlohmann::json to_json(const Manifest& m);

}  // namespace ballast::data
