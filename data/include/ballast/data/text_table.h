#pragma once
// Tolerant reader for delimited text as lab software exports it: comma, semicolon, tab or
// whitespace; decimal point or comma; UTF-8 (with or without BOM), UTF-16 with BOM, or Latin-1;
// free preamble lines, '#' metadata lines ("# key: value"), a header row with units in brackets
// ("Zeit [s]", "Kraft (kN)", "Weg in mm", "Weg/mm") or in a separate unit row.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ballast::data {

struct TextColumn {
  std::string header;  // as written (trimmed), "column <n>" for a file without a header
  std::string name;    // the header without its unit
  std::string unit;    // as written; empty when the file gives none
  std::size_t index = 0;  // 1-based position in the row
  std::vector<double> values;
};

struct TextTable {
  std::filesystem::path file;
  std::string encoding;       // "utf-8", "utf-8-bom", "utf-16le", "utf-16be", "latin-1"
  char delimiter = ';';       // ' ' for whitespace-separated files
  bool decimal_comma = false;
  std::map<std::string, std::string> metadata;  // from "# key: value" lines, keys normalised
  std::size_t header_line = 0;                   // 0 when the file has no header
  std::size_t unit_line = 0;                     // 0 when units are in the header or absent
  std::vector<TextColumn> columns;
  std::vector<std::size_t> row_lines;            // source line of each data row

  std::size_t rows() const { return row_lines.size(); }
  // The column whose normalised name equals normalize_header(name); nullptr if none.
  const TextColumn* find(std::string_view name) const;
};

// Throws ParseError naming the file, line and column: empty file, no data, a cell that is not a
// finite number, a row with a different number of fields than the header.
TextTable parse_text_table(std::string_view bytes, const std::filesystem::path& file);
TextTable read_text_table(const std::filesystem::path& file);  // DataError if unreadable

// Case-folded, German umlauts and sharp s folded to ASCII, '_' as space, runs of space collapsed.
std::string normalize_header(std::string_view header);

}  // namespace ballast::data
