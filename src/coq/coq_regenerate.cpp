#include "ttql/coq/coq_regenerate.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "ttql/core/decide.hpp"
#include "ttql/core/errors.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/coq/coq_export.hpp"
#include "ttql/coq/coq_pair.hpp"
#include "ttql/documents/certificate.hpp"
#include "ttql/documents/rate_documents.hpp"
#include "ttql/rates/rate_series.hpp"

namespace ttql {
namespace fs = std::filesystem;
namespace {

// A certificate or summary of the directory: ttql-certify's own output, read back.
Json read_document(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw UsageError("coq: cannot read " + file.string() + " (is the directory a ttql-certify run?)");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return Json::parse(text.str());
  } catch (const std::exception& e) {
    throw UsageError("coq: " + file.string() + " is not JSON: " + e.what());
  }
}

// The member at `key` of `j`, or a UsageError naming the file.
const Json& member(const Json& j, const char* key, const fs::path& file) {
  if (!j.is_object() || !j.contains(key)) throw UsageError("coq: " + file.string() + " has no \"" + key + "\"");
  return j.at(key);
}

Rational rational_member(const Json& j, const char* key, const fs::path& file) {
  const Json& v = member(j, key, file);
  std::string why;
  auto q = v.is_string() ? parse_rational(v.get<std::string>(), why) : std::nullopt;
  if (!q) throw UsageError("coq: " + file.string() + ": \"" + key + "\" is not an exact rational");
  return *q;
}

RatInterval interval_member(const Json& j, const char* key, const fs::path& file) {
  const Json& v = member(j, key, file);
  return RatInterval{rational_member(v, "lo", file), rational_member(v, "hi", file)};
}

Verdict verdict_of(const Json& v, const fs::path& file) {
  const std::string s = v.is_string() ? v.get<std::string>() : "";
  if (s == "value") return enclosure_verdict();  // a value row (thm1 rhs) is written "value"
  if (const std::optional<Verdict> verdict = verdict_named(s)) return *verdict;
  throw UsageError("coq: " + file.string() + ": not a verdict: " + v.dump());
}

// A certificate file named in summary.json: a plain file name of the directory, about this input
// (a rates run has no input: sha256 empty).
Json certificate(const fs::path& dir, const Json& name, const std::string& sha256) {
  const std::string f = name.is_string() ? name.get<std::string>() : "";
  if (f.empty() || f.find('/') != std::string::npos || f == "." || f == "..")
    throw UsageError("coq: summary.json names a file that is not a plain file name: " + name.dump());
  const fs::path file = dir / f;
  Json doc = read_document(file);
  if (!sha256.empty() && member(member(doc, "input", file), "sha256", file) != sha256)
    throw UsageError("coq: " + file.string() + " is not about this pair file (its input.sha256 differs)");
  return doc;
}

// The Certificate a certificate was written from (certificate_json, read back).
Certificate instance_of(const Json& doc, const std::string& file_name, const fs::path& file) {
  static const std::set<std::string> header{"format", "tool", "input", "theorem", "params", "statement", "lhs", "rhs", "verdict"};
  Certificate in;
  in.theorem = member(doc, "theorem", file).get<std::string>();
  in.params = member(doc, "params", file);
  in.statement = member(doc, "statement", file).get<std::string>();
  in.lhs = interval_member(doc, "lhs", file);
  in.rhs = interval_member(doc, "rhs", file);
  in.verdict = verdict_of(member(doc, "verdict", file), file);
  in.details = Json::object();
  for (const auto& [k, v] : doc.items())
    if (!header.count(k)) in.details[k] = v;
  in.file = file_name;
  return in;
}

// The rates series a certificate was written from (rate_certificate_json, read back): the
// members coq_rates reads, rows included for thm1 only (no other series has a script).
RateSeries series_of(const Json& doc, const fs::path& file) {
  RateSeries s;
  s.theorem = member(doc, "theorem", file).get<std::string>();
  const Json& params = member(doc, "params", file);
  s.form = member(params, "form", file).get<std::string>();
  s.ratio = member(params, "gamma_beta", file).get<std::string>();
  if (s.theorem != "thm1") return s;
  s.thm1 = RateSeries::Thm1Constants{rational_member(params, "e1", file),
                                     rational_member(params, "delta", file), {}, 0, 0};
  for (const Json& r : member(doc, "rows", file)) {
    RateRow row;
    row.n = (r.contains("n") ? member(r, "n", file) : member(r, "n_from", file)).get<std::uint64_t>();
    row.last = r.contains("n") ? row.n : member(r, "n_to", file).get<std::uint64_t>();
    row.scale = r.contains("scale") ? r.at("scale").get<std::uint64_t>() : 0;
    row.lhs = interval_member(r, "lhs", file);
    row.rhs = interval_member(r, "rhs", file);
    row.verdict = verdict_of(member(r, "verdict", file), file);
    s.rows.push_back(std::move(row));
  }
  return s;
}

}  // namespace

CoqRunInput coq_run_input(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  const Json summary = read_document(file);
  if (member(summary, "format", file) != kCertFormat) throw UsageError("coq: " + file.string() + " is not of format ttql-cert/1");
  if (!summary.contains("input")) return CoqRunInput{};  // a rates run: no pair file
  const Json& input = member(summary, "input", file);
  return CoqRunInput{member(input, "sha256", file).get<std::string>(), member(input, "normalized", file).get<bool>()};
}

std::vector<std::pair<std::string, std::string>> regenerate_coq_scripts(const MdpPair* pair, const std::string& sha256,
                                                                        const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  const Json summary = read_document(file);
  if (pair && member(member(summary, "input", file), "sha256", file) != sha256)
    throw UsageError("coq: " + dir.string() + " is not a run on this pair file (summary.json's input.sha256 differs)");
  if (!pair && summary.contains("input")) throw UsageError("coq: " + dir.string() + " is a run on a pair file: give it (--mdp)");
  if (pair && pair->source.ragged()) throw UsageError(std::string("coq: ") + kCoqRaggedRefusal);
  std::vector<Certificate> instances;
  // pair.v is written only up to kCoqPairMaxEntries: above, its certificates are not read.
  if (pair && pair->source.states * pair->source.actions * pair->source.states <= kCoqPairMaxEntries)
    for (const Json& row : member(summary, "instances", file)) {
      const std::string theorem = member(row, "theorem", file).get<std::string>();
      if (theorem != "qstar" && theorem != "delta" && theorem != "prop1" && theorem != "prop1.chain" &&
          theorem != "prop1.step")
        continue;
      const Json& name = member(row, "file", file);
      instances.push_back(instance_of(certificate(dir, name, sha256), name.get<std::string>(), dir / name.get<std::string>()));
    }
  std::vector<RateSeries> series;
  std::set<std::string> seen;
  const char* rates_key = pair ? "rates" : "instances";  // a rates run lists its rows as instances
  if (summary.contains(rates_key))
    for (const Json& row : summary.at(rates_key)) {
      const Json& name = member(row, "file", file);
      if (!seen.insert(name.dump()).second) continue;  // one summary row per verdict run of a series
      series.push_back(series_of(certificate(dir, name, sha256), dir / name.get<std::string>()));
    }
  std::vector<const RateSeries*> rates;
  for (const auto& s : series) rates.push_back(&s);
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> notes;
  if (pair) {
    add_pair_coq_scripts(*pair, instances, rates, files, notes);
  } else {
    for (const RateSeries& s : series) {  // what ttql-certify rates --coq writes
      const std::string name = rate_file_name(s);
      if (auto script = coq_rates(s, name)) {
        for (const auto& n : script->not_covered) notes.push_back(name + ": " + n);
        files.emplace_back(script->file, std::move(script->text));
      } else {
        notes.push_back(name + ": no Coq script (" + coq_rates_why_none(s) + ")");
      }
    }
  }
  add_coq_report(files, notes);
  return files;
}

}  // namespace ttql
