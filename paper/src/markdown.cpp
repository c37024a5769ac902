#include "ballast/paper/markdown.h"

#include <sstream>
#include <vector>

namespace ballast::paper {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Inline markup: **bold**, `code`, ![alt](src) and [text](href).
std::string inline_html(const std::string& text) {
  std::string s = escape(text), out;
  for (size_t i = 0; i < s.size();) {
    if (s.compare(i, 2, "**") == 0) {
      size_t end = s.find("**", i + 2);
      if (end != std::string::npos) {
        out += "<strong>" + s.substr(i + 2, end - i - 2) + "</strong>";
        i = end + 2;
        continue;
      }
    }
    if (s[i] == '`') {
      size_t end = s.find('`', i + 1);
      if (end != std::string::npos) {
        out += "<code>" + s.substr(i + 1, end - i - 1) + "</code>";
        i = end + 1;
        continue;
      }
    }
    const bool image = s.compare(i, 2, "![") == 0;
    if (image || s[i] == '[') {
      size_t close = s.find("](", i);
      size_t end = close == std::string::npos ? close : s.find(')', close);
      if (end != std::string::npos) {
        const std::string label = s.substr(i + (image ? 2 : 1), close - i - (image ? 2 : 1));
        const std::string href = s.substr(close + 2, end - close - 2);
        out += image ? "<img src=\"" + href + "\" alt=\"" + label + "\">" : "<a href=\"" + href + "\">" + label + "</a>";
        i = end + 1;
        continue;
      }
    }
    out += s[i++];
  }
  return out;
}

std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> cells;
  std::string t = line;
  if (!t.empty() && t.front() == '|') t.erase(0, 1);
  if (!t.empty() && t.back() == '|') t.pop_back();
  std::stringstream in(t);
  std::string cell;
  while (std::getline(in, cell, '|')) {
    const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return cells;
}

}  // namespace

std::string markdown_to_html(const std::string& markdown, const std::string& title) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << escape(title)
    << "</title>\n<style>body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em;line-height:1.4}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:.2em .5em;text-align:right}"
       "td:first-child,th:first-child{text-align:left}img{max-width:100%}pre{background:#f4f4f4;padding:.5em;"
       "overflow:auto}.banner{background:#fde2e2;border:2px solid #c00;padding:.6em}</style></head><body>\n";
  std::istringstream in(markdown);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  for (size_t i = 0; i < lines.size();) {
    const std::string& l = lines[i];
    if (l.empty()) {
      ++i;
      continue;
    }
    if (l.starts_with("```")) {
      h << "<pre>";
      for (++i; i < lines.size() && !lines[i].starts_with("```"); ++i) h << escape(lines[i]) << "\n";
      h << "</pre>\n";
      ++i;
      continue;
    }
    if (l.starts_with("#")) {
      const size_t level = l.find_first_not_of('#');
      h << "<h" << level << ">" << inline_html(l.substr(level + 1)) << "</h" << level << ">\n";
      ++i;
      continue;
    }
    if (l.starts_with("|")) {
      h << "<table>\n";
      bool header = true;
      for (; i < lines.size() && lines[i].starts_with("|"); ++i) {
        if (lines[i].find("---") != std::string::npos) continue;
        h << "<tr>";
        for (const auto& c : split_row(lines[i])) h << (header ? "<th>" : "<td>") << inline_html(c) << (header ? "</th>" : "</td>");
        h << "</tr>\n";
        header = false;
      }
      h << "</table>\n";
      continue;
    }
    if (l.starts_with("> ")) {
      h << "<p class=\"banner\">" << inline_html(l.substr(2)) << "</p>\n";
      ++i;
      continue;
    }
    h << "<p>";
    for (bool first = true; i < lines.size() && !lines[i].empty() && !lines[i].starts_with("|") &&
                            !lines[i].starts_with("#") && !lines[i].starts_with("```");
         ++i, first = false)
      h << (first ? "" : "\n") << inline_html(lines[i]);
    h << "</p>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace ballast::paper
