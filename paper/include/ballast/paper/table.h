#pragma once
// A table of the paper rebuilt from results: every cell is our number beside the published one.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ballast::paper {

struct Cell {
  std::optional<double> ours;   // empty: not computed (the cell says why in the table's notes)
  std::optional<double> paper;  // empty: the paper publishes no value here
  int digits = 1;               // decimals shown
  std::optional<double> difference() const {
    if (ours && paper) return *ours - *paper;
    return std::nullopt;
  }
};

struct Row {
  std::vector<std::string> keys;  // leading text columns (ballast, normal load)
  std::vector<Cell> cells;
};

struct Table {
  std::string id;                 // "table2"
  std::string title;
  std::vector<std::string> key_columns;
  std::vector<std::string> value_columns;  // with units, e.g. "B [kN/mm]"
  std::vector<Row> rows;
  std::vector<std::string> notes;  // provenance, surrogate warnings

  bool all_cells_finite() const;
};

std::string to_markdown(const Table& t);
std::string to_csv(const Table& t);
std::string to_latex(const Table& t);
// Writes <dir>/<id>.md, .csv and .tex atomically.
void write_table(const Table& t, const std::filesystem::path& dir);

}  // namespace ballast::paper
