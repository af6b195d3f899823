// Reading the documents of a run directory for the report: fields that must be there (else
// the directory is refused, exit 2), numbers for plots, and the labels of a directory.
#pragma once
#include <cstdint>
#include <string>

#include "ttql/report/report_input.hpp"

namespace ttql {

// Throws UsageError "<run>/<file>: why".
[[noreturn]] void refuse(const RunDirectory& run, const std::string& file, const std::string& why);
// j[key], or refuse: j is not an object holding key.
const Json& field(const RunDirectory& run, const std::string& file, const Json& j, const char* key);
// j[key] as a string, or refuse.
std::string text_field(const RunDirectory& run, const std::string& file, const Json& j, const char* key);
// A rational's text ("3/5") as the nearest double, NaN if it is not one: for plots only.
double to_double(const std::string& rational);
// The midpoint of an enclosure {"lo", "hi"} as a double: for plots only.
double mid(const Json& enclosure);
// The directory as given ("certs/hand-pair"), and its own name ("hand-pair"), for legends.
std::string dir_label(const RunDirectory& run);
std::string short_name(const RunDirectory& run);

// One decided instance, or one row of a rates or audit certificate.
struct ReportItem {
  std::size_t run;
  std::string file;       // certificate file
  std::string verdict;    // holds, violated, undecided (audits: violated, consistent, undecided, no-runs)
  std::uint64_t n = 0;    // rates and audit rows
  std::string series;     // rates: "c = 3/5", audits: the setting; "" for pair instances
  Json params;
  std::uint64_t n_last = 0;  // a rates range row's last n (0 or n: a row of one n)
};

// "violated at n = 1, 2; holds at n = 3..100, 10^3 (99 points)" for the rows of one series.
std::string series_summary(const std::vector<const ReportItem*>& rows);

}  // namespace ttql
