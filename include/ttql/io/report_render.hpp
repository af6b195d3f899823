// The reviewer's report as one self-contained HTML page (inline CSS and SVG; no script, no
// network) or as Markdown with the same content (exact values as footnotes, SVG inline).
#pragma once
#include <string>

#include "ttql/io/report_model.hpp"

namespace ttql {

// Every page carries its mark near its start, so that a later `report --out` knows the file
// for an earlier report, and replaces it without --force (ttql/io/output_file.hpp).
inline constexpr const char* kReportHtmlMark = "<meta name=\"generator\" content=\"ttql-certify report\">";
inline constexpr const char* kReportMarkdownMark = "<!-- generator: ttql-certify report -->";

std::string render_report_html(const ReportModel& m);
std::string render_report_markdown(const ReportModel& m);

}  // namespace ttql
