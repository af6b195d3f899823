// The reviewer's report as one self-contained HTML page (inline CSS and SVG; no script, no
// network) or as Markdown with the same content (exact values as footnotes, SVG inline).
#pragma once
#include <string>

#include "ttql/io/report_model.hpp"

namespace ttql {

std::string render_report_html(const ReportModel& m);
std::string render_report_markdown(const ReportModel& m);

}  // namespace ttql
