#include "ttql/report/report_fields.hpp"
// Also relative_href and shown_number of report_model.hpp: what a number and a link look like.

#include "ttql/core/rational.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "ttql/core/input_error.hpp"
#include "ttql/report/report.hpp"
#include "ttql/report/report_model.hpp"
#include "ttql/report/report_text.hpp"

namespace ttql {
namespace fs = std::filesystem;

[[noreturn]] void refuse(const RunDirectory& run, const std::string& file, const std::string& why) {
  throw UsageError((run.path / file).string() + ": " + why);
}

const Json& field(const RunDirectory& run, const std::string& file, const Json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) refuse(run, file, std::string("missing field ") + key);
  return j.at(key);
}
std::string text_field(const RunDirectory& run, const std::string& file, const Json& j, const char* key) {
  const Json& v = field(run, file, j, key);
  if (!v.is_string()) refuse(run, file, std::string("field ") + key + " is not a string");
  return v.get<std::string>();
}

double to_double(const std::string& rational) {
  std::string why;
  const auto q = parse_rational(rational, why);
  return q ? q->convert_to<double>() : NAN;
}
double mid(const Json& enclosure) {
  return (to_double(enclosure.value("lo", "")) + to_double(enclosure.value("hi", ""))) / 2;
}

std::string dir_label(const RunDirectory& run) { return run.path.lexically_normal().generic_string(); }
// The directory's own name ("hand-pair" for certs/hand-pair/), for legends.
std::string short_name(const RunDirectory& run) {
  fs::path p = run.path.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

std::string relative_href(const fs::path& target, const fs::path& from_dir) {
  const fs::path rel = fs::weakly_canonical(fs::absolute(target)).lexically_relative(fs::weakly_canonical(fs::absolute(from_dir)));
  return percent_encode_path(rel.generic_string());
}

ShownNumber shown_number(const std::string& lo, const std::string& hi, int digits) {
  const RatInterval x = interval_from_text(lo, hi);
  const std::string exact = exact_text(x), outward = display_outward(x, digits);
  if (display_is_exact(x, digits)) return {outward, exact, true};
  // An exact rational short enough to read is shown as itself, its decimals (outward) beside.
  if (x.is_point() && exact.size() <= kShownFractionChars) return {exact + " ∈ " + outward, exact, true};
  return {outward, exact, false};
}

std::string series_summary(const std::vector<const ReportItem*>& rows) {
  std::map<std::string, std::vector<std::pair<std::uint64_t, std::uint64_t>>> by;
  for (const ReportItem* r : rows) by[r->verdict].emplace_back(r->n, std::max(r->n, r->n_last));
  std::string out;
  for (const char* v : {"violated", "undecided", "holds", "supported", "not-refuted", "no-runs", "value"}) {
    auto it = by.find(v);
    if (it == by.end()) continue;
    std::sort(it->second.begin(), it->second.end());
    out += (out.empty() ? "" : "; ") + std::string(v == std::string("value") ? "values" : v) + " at n = " + display_n_ranges(it->second);
  }
  return out;
}

}  // namespace ttql
