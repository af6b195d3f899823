#include "ttql/documents/rate_documents.hpp"

#include "ttql/documents/certificate.hpp"

#include <algorithm>
#include <optional>

#include "ttql/core/sha256.hpp"
#include "ttql/paper/paper_results.hpp"
#include "ttql/rates/rate_grid.hpp"
#include "ttql/rates/rates_endpoints.hpp"

namespace ttql {
namespace {

// Rows carry their factor enclosures ("terms") up to this many rows; larger sweeps carry
// lhs and rhs only (a checker recomputes each side from the definitions anyway).
constexpr std::size_t kTermsMaxRows = 10000;

// Row 2j is pair j's hypothesis, row 2j+1 its conclusion.
Json lemma_key(const RateSeries& s, std::uint64_t row_id) {
  const auto& [a, b] = s.lemma_pairs.at(row_id / 2);
  return Json{{"a", a}, {"b", b}, {"part", row_id % 2 ? "conclusion" : "hypothesis"}};
}

Json scaled_json(const RatInterval& e, std::uint64_t scale) {
  Json j = interval_json(e);
  if (scale != 0) j["scale"] = scale;
  return j;
}

}  // namespace

const char* row_verdict_name(const RateSeries& s, Verdict v) { return s.claims ? verdict_name(v) : "value"; }

std::string rate_file_name(const RateSeries& s) {
  auto token = [](std::string t) {
    for (char& ch : t)
      if (ch == '/') ch = '_';
    return t;
  };
  // A c with a long text (gamma read from a long decimal) would exceed the file system's
  // 255-byte names: its first 40 characters and a digest of the whole keep names short and distinct.
  std::string ratio = token(s.ratio);
  if (ratio.size() > 64) ratio = ratio.substr(0, 40) + "-" + sha256_hex(s.ratio).substr(0, 16);
  return s.theorem + "-" + token(s.form) + (s.ratio == "-" ? "" : "-c" + ratio) + ".json";
}

Json rate_certificate_json(const RateSeries& s, unsigned precision, const std::string& file, bool with_terms) {
  Json rows = Json::array();
  std::vector<std::pair<std::uint64_t, std::uint64_t>> grid;
  for (std::uint64_t n : s.outside_domain) grid.emplace_back(n, n);
  for (const auto& r : s.rows) {
    grid.emplace_back(r.n, r.last);
    Json j = s.theorem == "lemma2" ? lemma_key(s, r.n)
             : r.last == r.n       ? Json{{"n", r.n}}
                                   : Json{{"n_from", r.n}, {"n_to", r.last}};
    if (r.scale != 0) j["scale"] = r.scale;
    j["lhs"] = interval_json(r.lhs);
    j["rhs"] = interval_json(r.rhs);
    j["verdict"] = row_verdict_name(s, r.verdict);
    if (s.theorem != "lemma2" && s.rows.size() <= kTermsMaxRows && with_terms && !r.terms.empty()) {
      Json terms = Json::object();
      for (const auto& [name, value] : r.terms) terms[name] = scaled_json(value.value, value.scale);
      j["terms"] = terms;
    }
    rows.push_back(j);
  }
  Json params{{"gamma_beta", s.ratio}, {"form", s.form}};
  if (s.theorem != "lemma2") {  // the grid: rows and outside_domain cover exactly these n
    std::sort(grid.begin(), grid.end());
    params["n"] = format_n_ranges(grid);
  }
  if (s.thm1) {
    params["e1"] = rational_json(s.thm1->e1);
    params["delta"] = rational_json(s.thm1->delta);
    if (!s.thm1->c_sequence.empty()) {
      Json cs = Json::array();
      for (const auto& x : s.thm1->c_sequence) cs.push_back(rational_json(x));
      params["c_sequence"] = cs;
    }
    if (s.thm1->pairs != 0) {
      params["pairs"] = s.thm1->pairs;
      params["range"] = rational_json(s.thm1->range);
    }
  }
  return Json{{"format", kCertFormat},
              {"tool", std::string("ttql-certify ") + TTQL_VERSION},
              {"theorem", s.theorem},
              {"params", params},
              {"statement", s.statement},
              {"definitions", s.definitions},
              {"precision_bits", precision},
              {"outside_domain", s.outside_domain},
              {"rows", rows},
              {"file", file}};
}

Json rate_summary_rows(const RateSeries& s, const std::string& file) {
  Json out = Json::array();
  for (const auto& run : merge_runs(s)) {
    // The hull of the run's rows, each brought to the run's largest scale.
    std::uint64_t scale = 0;
    for (std::size_t j = run.first_row; j <= run.last_row; ++j) scale = std::max(scale, s.rows[j].scale);
    std::optional<RatInterval> lhs, rhs;
    auto hull = [](std::optional<RatInterval>& h, const RatInterval& e) {
      h = h ? RatInterval{std::min(h->lo, e.lo), std::max(h->hi, e.hi)} : e;
    };
    for (std::size_t j = run.first_row; j <= run.last_row; ++j) {
      hull(lhs, rescale_bounded(s.rows[j].lhs, scale - s.rows[j].scale));
      hull(rhs, rescale_bounded(s.rows[j].rhs, scale - s.rows[j].scale));
    }
    Json n = run.points == 1 ? Json(run.first) : Json(format_n_ranges(run.ranges));
    Json params{{"gamma_beta", s.ratio}, {"n", n}, {"points", run.points}, {"form", s.form}};
    if (s.theorem == "lemma2") params = lemma_key(s, s.rows[run.last_row].n);
    Json row{{"theorem", s.theorem}, {"params", params}, {"verdict", row_verdict_name(s, run.verdict)}};
    if (scale != 0) row["scale"] = scale;
    row["lhs"] = interval_json(*lhs);
    row["rhs"] = interval_json(*rhs);
    row["file"] = file;
    out.push_back(row);
  }
  return out;
}

Json rates_summary_json(const std::vector<RateSeries>& all, unsigned precision) {
  Json rows = Json::array(), findings = Json::array();
  for (const auto& s : all) {
    const std::string file = rate_file_name(s);
    for (const auto& r : rate_summary_rows(s, file)) rows.push_back(r);
    Json violated = Json::array();
    std::optional<std::uint64_t> smallest;
    for (const auto& run : merge_runs(s)) {
      if (!s.claims || run.verdict != Verdict::violated) continue;
      violated.push_back(format_n_ranges(run.ranges));
      if (!smallest) smallest = run.first;
    }
    if (smallest && s.theorem != "lemma2")
      findings.push_back(Json{{"theorem", s.theorem}, {"form", s.form}, {"gamma_beta", s.ratio}, {"violated_n", violated},
                              {"smallest_violating_n", *smallest}, {"file", file}});
  }
  const ResultTally total = total_tally(tally_results({}, all));
  return Json{{"format", kCertFormat},
              {"tool", std::string("ttql-certify ") + TTQL_VERSION},
              {"precision_bits", precision},
              {"counts", Json{{"holds", total.holds}, {"violated", total.violated}, {"undecided", total.undecided}}},
              {"violations", findings},
              {"instances", rows}};
}

}  // namespace ttql
