#include "ballast/data/text_table.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "ballast/data/encoding.h"
#include "ballast/data/error.h"

namespace ballast::data {

namespace {

struct Line {
  std::size_t number;
  std::string text;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<Line> split_lines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t number = 1, start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != '\n' && text[i] != '\r') continue;
    lines.push_back({number++, text.substr(start, i - start)});
    if (i + 1 < text.size() && text[i] == '\r' && text[i + 1] == '\n') ++i;
    start = i + 1;
  }
  return lines;
}

bool is_comment(std::string_view line) { return trim(line).starts_with('#'); }
bool is_blank(std::string_view line) { return trim(line).empty(); }

// Splits at the delimiter (' ' = runs of whitespace), honouring double quotes; trailing empty
// fields are dropped so that lines ending in a delimiter count like those that do not.
std::vector<std::string> split_fields(std::string_view line, char delimiter) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false, any = false;
  auto flush = [&] {
    fields.emplace_back(trim(field));
    field.clear();
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"' && trim(field).empty()) {
      quoted = true;
      any = true;
    } else if (delimiter == ' ' ? std::isspace(static_cast<unsigned char>(c)) != 0 : c == delimiter) {
      if (delimiter == ' ' && trim(field).empty() && !any) continue;  // runs of whitespace
      flush();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  if (any || !field.empty() || (!fields.empty() && delimiter != ' ')) flush();
  while (!fields.empty() && fields.back().empty()) fields.pop_back();
  return fields;
}

enum class Cell { number, not_finite, text };

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// "1.234,5" in a decimal-comma file: a '.' only as a thousands separator between groups of three.
bool valid_thousands(std::string_view integer_part) {
  std::size_t start = 0;
  if (!integer_part.empty() && (integer_part[0] == '-' || integer_part[0] == '+')) start = 1;
  std::vector<std::string_view> groups;
  for (std::size_t i = start;;) {
    const auto dot = integer_part.find('.', i);
    groups.push_back(integer_part.substr(i, dot == std::string_view::npos ? std::string_view::npos : dot - i));
    if (dot == std::string_view::npos) break;
    i = dot + 1;
  }
  if (groups.front().empty() || groups.front().size() > 3 || !all_digits(groups.front())) return false;
  return std::all_of(groups.begin() + 1, groups.end(), [](std::string_view g) { return g.size() == 3 && all_digits(g); });
}

Cell parse_cell(std::string_view token, bool decimal_comma, double& value) {
  std::string t(trim(token));
  std::string lower = t;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* marker : {"nan", "-nan", "+nan", "inf", "-inf", "+inf", "infinity", "-infinity", "#nv", "#n/a", "n/a", "na"})
    if (lower == marker) return Cell::not_finite;
  if (t.empty()) return Cell::text;
  if (decimal_comma) {
    const auto comma = t.find(',');
    const std::string integer_part = t.substr(0, comma);
    if (integer_part.find('.') != std::string::npos) {
      if (!valid_thousands(integer_part)) return Cell::text;
      t.erase(std::remove(t.begin(), t.begin() + long(integer_part.size()), '.'), t.begin() + long(integer_part.size()));
    }
    std::replace(t.begin(), t.end(), ',', '.');
  }
  const char* first = t.data();
  if (*first == '+') ++first;
  const char* last = t.data() + t.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last) return Cell::text;
  return std::isfinite(value) ? Cell::number : Cell::not_finite;
}

bool numeric_row(const std::vector<std::string>& fields, bool decimal_comma) {
  std::size_t numeric = 0;
  double v;
  for (const auto& f : fields)
    if (parse_cell(f, decimal_comma, v) != Cell::text) ++numeric;
  return !fields.empty() && 2 * numeric >= fields.size() + (fields.size() == 1 ? 1 : 0);
}

bool decimal_comma_token(std::string_view t) {
  const auto comma = t.find(',');
  if (comma == std::string_view::npos || comma == 0 || comma + 1 >= t.size()) return false;
  return std::isdigit(static_cast<unsigned char>(t[comma - 1])) && all_digits(t.substr(comma + 1));
}

struct Count {
  std::size_t mode = 0, frequency = 0;
};

Count field_count_mode(const std::vector<const Line*>& lines, char delimiter) {
  std::map<std::size_t, std::size_t> histogram;
  for (const Line* l : lines) ++histogram[split_fields(l->text, delimiter).size()];
  Count best;
  for (auto [count, frequency] : histogram)
    if (frequency > best.frequency || (frequency == best.frequency && count > best.mode)) best = {count, frequency};
  return best;
}

// The delimiter whose field count is the same on most lines; ';' and tab before ',', and
// whitespace before ',' when the whitespace-separated tokens carry decimal commas.
char sniff_delimiter(const std::vector<const Line*>& lines) {
  const std::size_t needed = (lines.size() * 3 + 4) / 5;
  for (char d : {';', '\t'}) {
    const Count c = field_count_mode(lines, d);
    if (c.mode > 1 && c.frequency >= needed) return d;
  }
  const Count space = field_count_mode(lines, ' ');
  if (space.mode > 1 && space.frequency >= needed) {
    std::size_t comma_tokens = 0, tokens = 0;
    for (const Line* l : lines)
      for (const auto& t : split_fields(l->text, ' ')) ++tokens, comma_tokens += decimal_comma_token(t);
    if (2 * comma_tokens > tokens) return ' ';
  }
  const Count comma = field_count_mode(lines, ',');
  if (comma.mode > 1 && comma.frequency >= needed) return ',';
  return ' ';
}

bool detect_decimal_comma(const std::vector<const Line*>& lines, char delimiter) {
  if (delimiter == ',') return false;
  for (const Line* l : lines)
    for (const auto& t : split_fields(l->text, delimiter))
      if (decimal_comma_token(t)) return true;
  return false;
}

struct NameUnit {
  std::string name, unit;
};

std::string strip_brackets(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && ((s.front() == '[' && s.back() == ']') || (s.front() == '(' && s.back() == ')')))
    s = trim(s.substr(1, s.size() - 2));
  return std::string(s);
}

NameUnit split_header(std::string_view header) {
  header = trim(header);
  if (!header.empty() && (header.back() == ']' || header.back() == ')')) {
    const char open = header.back() == ']' ? '[' : '(';
    const auto at = header.rfind(open);
    if (at != std::string_view::npos && at > 0)
      return {std::string(trim(header.substr(0, at))), strip_brackets(header.substr(at))};
  }
  if (const auto at = header.rfind(" in "); at != std::string_view::npos) {
    const auto unit = trim(header.substr(at + 4));
    if (!unit.empty() && unit.find(' ') == std::string_view::npos)
      return {std::string(trim(header.substr(0, at))), std::string(unit)};
  }
  if (const auto at = header.rfind('/'); at != std::string_view::npos && at > 0 && header.size() - at <= 6) {
    const auto unit = trim(header.substr(at + 1));
    if (!unit.empty() && unit.find(' ') == std::string_view::npos && !all_digits(unit))
      return {std::string(trim(header.substr(0, at))), std::string(unit)};
  }
  return {std::string(header), ""};
}

bool looks_like_unit_row(const std::vector<std::string>& fields) {
  return std::all_of(fields.begin(), fields.end(), [](const std::string& f) {
    const std::string u = strip_brackets(f);
    return u.size() <= 6 && u.find(' ') == std::string::npos;
  });
}

void read_metadata(std::string_view line, std::map<std::string, std::string>& metadata) {
  line = trim(line);
  if (line.starts_with('#')) line = trim(line.substr(1));
  const auto colon = line.find(':');
  if (colon == std::string_view::npos || colon == 0) return;
  metadata[normalize_header(line.substr(0, colon))] = std::string(trim(line.substr(colon + 1)));
}

}  // namespace

std::string normalize_header(std::string_view header) {
  std::string out;
  bool space = false;
  auto put = [&](std::string_view s) {
    if (space && !out.empty()) out += ' ';
    space = false;
    out += s;
  };
  for (std::size_t i = 0; i < header.size(); ++i) {
    const auto c = static_cast<unsigned char>(header[i]);
    if (std::isspace(c) || c == '_') {
      space = true;
    } else if (c == 0xC3 && i + 1 < header.size()) {
      const auto d = static_cast<unsigned char>(header[++i]);
      switch (d) {
        case 0xA4: case 0x84: put("ae"); break;
        case 0xB6: case 0x96: put("oe"); break;
        case 0xBC: case 0x9C: put("ue"); break;
        case 0x9F: put("ss"); break;
        default: put(std::string{char(c), char(d)});
      }
    } else {
      put(std::string(1, char(std::tolower(c))));
    }
  }
  return out;
}

const TextColumn* TextTable::find(std::string_view name) const {
  const std::string wanted = normalize_header(name);
  for (const auto& c : columns)
    if (normalize_header(c.name) == wanted || normalize_header(c.header) == wanted) return &c;
  return nullptr;
}

TextTable parse_text_table(std::string_view bytes, const std::filesystem::path& file) {
  TextTable table;
  table.file = file;
  DecodedText decoded = decode_text(bytes);
  table.encoding = decoded.encoding;
  const std::vector<Line> lines = split_lines(decoded.utf8);

  std::vector<const Line*> content;  // neither blank nor comment
  std::size_t comments = 0;
  for (const Line& l : lines) {
    if (is_comment(l.text)) read_metadata(l.text, table.metadata), ++comments;
    else if (!is_blank(l.text)) content.push_back(&l);
  }
  if (content.empty()) throw ParseError(file, 1, 0, comments == 0 ? "empty file" : "no table, only comments");

  std::vector<const Line*> sample(content.begin(), content.begin() + long(std::min<std::size_t>(content.size(), 200)));
  table.delimiter = sniff_delimiter(sample);
  table.decimal_comma = detect_decimal_comma(sample, table.delimiter);
  const std::size_t width = field_count_mode(sample, table.delimiter).mode;

  std::size_t first_data = content.size();
  for (std::size_t i = 0; i < content.size(); ++i) {
    const auto fields = split_fields(content[i]->text, table.delimiter);
    if (fields.size() == width && numeric_row(fields, table.decimal_comma)) {
      first_data = i;
      break;
    }
  }
  if (first_data == content.size())
    throw ParseError(file, content.back()->number, 0,
                     "no data rows: no line with " + std::to_string(width) + " mostly numeric fields");

  // Header (and a unit row) are the non-numeric lines of the same width just above the data.
  std::vector<std::string> headers, units;
  std::size_t preamble_end = first_data;
  if (first_data >= 1) {
    const auto above = split_fields(content[first_data - 1]->text, table.delimiter);
    if (above.size() == width) {
      preamble_end = first_data - 1;
      const bool two = first_data >= 2 && split_fields(content[first_data - 2]->text, table.delimiter).size() == width;
      if (two && looks_like_unit_row(above)) {
        preamble_end = first_data - 2;
        headers = split_fields(content[first_data - 2]->text, table.delimiter);
        units = above;
        table.header_line = content[first_data - 2]->number;
        table.unit_line = content[first_data - 1]->number;
      } else {
        headers = above;
        table.header_line = content[first_data - 1]->number;
      }
    }
  }
  for (std::size_t i = 0; i < preamble_end; ++i) read_metadata(content[i]->text, table.metadata);

  table.columns.resize(width);
  for (std::size_t c = 0; c < width; ++c) {
    TextColumn& col = table.columns[c];
    col.index = c + 1;
    if (headers.empty()) {
      col.header = col.name = "column " + std::to_string(c + 1);
    } else {
      col.header = headers[c];
      NameUnit nu = split_header(headers[c]);
      col.name = nu.name;
      col.unit = units.empty() ? nu.unit : strip_brackets(units[c]);
    }
    col.values.reserve(content.size() - first_data);
  }

  for (std::size_t i = first_data; i < content.size(); ++i) {
    const Line& line = *content[i];
    const auto fields = split_fields(line.text, table.delimiter);
    if (fields.size() != width) {
      const std::string reference =
          table.header_line ? "the header on line " + std::to_string(table.header_line) : "the first data row";
      throw ParseError(file, line.number, std::min(fields.size(), width) + 1,
                       "expected " + std::to_string(width) + " fields like " + reference + ", found " +
                           std::to_string(fields.size()));
    }
    for (std::size_t c = 0; c < width; ++c) {
      double v = 0;
      switch (parse_cell(fields[c], table.decimal_comma, v)) {
        case Cell::number: table.columns[c].values.push_back(v); break;
        case Cell::not_finite:
          throw ParseError(file, line.number, c + 1,
                           "'" + fields[c] + "' in column '" + table.columns[c].header + "' is not a finite number");
        case Cell::text:
          throw ParseError(file, line.number, c + 1,
                           "'" + fields[c] + "' in column '" + table.columns[c].header + "' is not a number" +
                               (table.decimal_comma ? " (this file uses a decimal comma)" : ""));
      }
    }
    table.row_lines.push_back(line.number);
  }
  return table;
}

TextTable read_text_table(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DataError(file.string() + ": cannot open for reading");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw DataError(file.string() + ": read error");
  return parse_text_table(bytes.str(), file);
}

}  // namespace ballast::data
