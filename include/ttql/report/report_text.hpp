// Text pieces of the reviewer's report (ttql-certify report): escaping for HTML and Markdown,
// Markdown tables, and exact rationals shown as decimals rounded outward.
#pragma once
#include <string>
#include <vector>

#include "ttql/core/interval.hpp"

namespace ttql {

// `text` with &, <, >, " and ' replaced by entities: safe in HTML text and in attribute values.
std::string html_escape(const std::string& text);

// A path for a URL: every byte but letters, digits and "-._~/" percent-encoded ("a b" -> "a%20b").
std::string percent_encode_path(const std::string& path);

// `text` safe in one Markdown table cell: a backslash before each character that Markdown
// would read as markup or as a cell border (\ ` * _ [ ] < > | #), newlines turned into spaces.
std::string markdown_escape(const std::string& text);

// A GitHub-flavoured Markdown table: the header row, the |---| row and one line per row.
// Cells are used as given (escape them first unless they are meant as Markdown). A row with
// fewer cells than the header is padded with empty cells; one with more is a broken
// precondition (PreconditionError: a bug, exit 5).
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

// An enclosure as decimals with `digits` significant digits, rounded outward, so that the text
// still encloses every value the enclosure does: "0.25" for the point 1/4 (exact in 6 digits),
// "[0.666666, 0.666667]" for the point 2/3, "[0.39035, 0.39036]" for 89/228 at 5 digits.
std::string display_outward(const RatInterval& x, int digits = 6);

// True when display_outward(x, digits) is x itself (a point with a short decimal expansion).
bool display_is_exact(const RatInterval& x, int digits = 6);

// The exact enclosure as text: "2/3" for a point, "[lo, hi]" otherwise (canonical rationals).
std::string exact_text(const RatInterval& x);

// Parses {"lo": "P/Q", "hi": "P/Q"} text endpoints; throws std::invalid_argument on bad text
// or lo > hi.
RatInterval interval_from_text(const std::string& lo, const std::string& hi);

}  // namespace ttql
