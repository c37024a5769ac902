#pragma once
// The small Markdown subset the report uses (headings, paragraphs, **bold**, pipe tables, images,
// fenced code), rendered to a self-contained HTML page. Not a general Markdown implementation.
#include <string>

namespace ballast::paper {

std::string markdown_to_html(const std::string& markdown, const std::string& title);

}  // namespace ballast::paper
