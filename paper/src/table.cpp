#include "ballast/paper/table.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "ballast/atomic_file.h"

namespace ballast::paper {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Appending, not "literal" + string: GCC 12 warns falsely (-Wrestrict) on the latter.
std::string signed_fixed(double v, int digits) {
  std::string out = v >= 0 ? "+" : "";
  out += fixed(v, digits);
  return out;
}

std::string opt(const std::optional<double>& v, int digits) { return v ? fixed(*v, digits) : ""; }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string latex_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '%' || c == '&' || c == '_' || c == '#' || c == '$') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

bool Table::all_cells_finite() const {
  for (const Row& r : rows)
    for (const Cell& c : r.cells)
      if (!c.ours || !std::isfinite(*c.ours)) return false;
  return true;
}

std::string to_markdown(const Table& t) {
  std::ostringstream o;
  o << "### " << t.title << "\n\n|";
  for (const auto& k : t.key_columns) o << " " << k << " |";
  for (const auto& v : t.value_columns) o << " " << v << " | paper | diff |";
  o << "\n|";
  for (size_t i = 0; i < t.key_columns.size(); ++i) o << "---|";
  for (size_t i = 0; i < t.value_columns.size(); ++i) o << "---:|---:|---:|";
  o << "\n";
  for (const Row& r : t.rows) {
    o << "|";
    for (const auto& k : r.keys) o << " " << k << " |";
    for (const Cell& c : r.cells) {
      const auto d = c.difference();
      o << " " << (c.ours ? fixed(*c.ours, c.digits) : "n/a") << " | " << (c.paper ? fixed(*c.paper, c.digits) : "-")
        << " | " << (d ? signed_fixed(*d, c.digits) : "") << " |";
    }
    o << "\n";
  }
  for (const auto& n : t.notes) o << "\n" << n << "\n";
  return o.str();
}

std::string to_csv(const Table& t) {
  std::ostringstream o;
  std::vector<std::string> header = t.key_columns;
  for (const auto& v : t.value_columns) {
    header.push_back(v);
    header.push_back(v + " (paper)");
    header.push_back(v + " (difference)");
  }
  for (size_t i = 0; i < header.size(); ++i) o << (i ? "," : "") << csv_field(header[i]);
  o << "\n";
  for (const Row& r : t.rows) {
    std::vector<std::string> f = r.keys;
    for (const Cell& c : r.cells) {
      // Full precision in CSV: it is for machines.
      const auto full = [](const std::optional<double>& v) { return v ? fixed(*v, 10) : std::string(); };
      f.push_back(full(c.ours));
      f.push_back(full(c.paper));
      f.push_back(full(c.difference()));
    }
    for (size_t i = 0; i < f.size(); ++i) o << (i ? "," : "") << csv_field(f[i]);
    o << "\n";
  }
  return o.str();
}

std::string to_latex(const Table& t) {
  std::ostringstream o;
  o << "% " << t.title << "\n\\begin{tabular}{" << std::string(t.key_columns.size(), 'l')
    << std::string(3 * t.value_columns.size(), 'r') << "}\n\\hline\n";
  bool first = true;
  for (const auto& k : t.key_columns) {
    o << (first ? "" : " & ") << latex_escape(k);
    first = false;
  }
  for (const auto& v : t.value_columns) o << " & " << latex_escape(v) << " & paper & diff.";
  o << " \\\\\n\\hline\n";
  for (const Row& r : t.rows) {
    first = true;
    for (const auto& k : r.keys) {
      o << (first ? "" : " & ") << latex_escape(k);
      first = false;
    }
    for (const Cell& c : r.cells) {
      const auto d = c.difference();
      o << " & " << (c.ours ? fixed(*c.ours, c.digits) : "n/a") << " & " << opt(c.paper, c.digits) << " & "
        << (d ? signed_fixed(*d, c.digits) : "");
    }
    o << " \\\\\n";
  }
  o << "\\hline\n\\end{tabular}\n";
  for (const auto& n : t.notes) o << "% " << n << "\n";
  return o.str();
}

void write_table(const Table& t, const std::filesystem::path& dir) {
  write_text_atomically(dir / (t.id + ".md"), to_markdown(t));
  write_text_atomically(dir / (t.id + ".csv"), to_csv(t));
  write_text_atomically(dir / (t.id + ".tex"), to_latex(t));
}

}  // namespace ballast::paper
