#include "ttql/campaign/campaign_summary.hpp"

#include <algorithm>
#include <map>
#include <optional>

#include "ttql/core/json_reader.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/documents/certificate.hpp"

namespace ttql {
namespace {

struct Tightness {
  Rational lo, hi;
  std::size_t task = 0;
};

struct TaskFacts {
  std::string pair_verdict;  // holds | violated | undecided
  std::map<std::string, std::map<std::string, long>> results;
  std::map<std::string, long> counts;
  std::optional<Tightness> tightness;
};

const JsonValue& member(const JsonValue& v, const char* key, const std::string& where) {
  const JsonValue* m = v.kind == JsonValue::Kind::object ? v.find(key) : nullptr;
  if (!m) throw InputError::file(where + ": no \"" + key + "\"");
  return *m;
}

Rational rational(const JsonValue& v, const std::string& where) {
  std::string why;
  const auto q = parse_rational(v.text, why);
  if (!q) throw InputError::file(where + ": not an exact rational: " + why);
  return *q;
}

TaskFacts read_task(const std::filesystem::path& file, std::size_t index) {
  const std::string where = file.string();
  std::string text;
  try {
    text = read_file_limited(where, std::size_t{1} << 30);
  } catch (const InputError& e) {
    throw InputError::file(where + ": " + e.reason);
  }
  const JsonValue s = read_json_strict(text);
  TaskFacts f;
  const JsonValue& pair = member(member(s, "counts_by_scope", where), "pair", where);
  f.pair_verdict = member(pair, "violated", where).text != "0"    ? "violated"
                   : member(pair, "undecided", where).text != "0" ? "undecided"
                                                                  : "holds";
  for (const auto& [k, v] : member(s, "counts", where).members) f.counts[k] += std::stol(v.text);
  std::optional<Rational> delta_lo, delta_hi, rhs_lo, rhs_hi;
  for (const JsonValue& i : member(s, "instances", where).items) {
    const std::string& theorem = member(i, "theorem", where).text;
    ++f.results[theorem][member(i, "verdict", where).text];
    if (theorem == "delta") {
      delta_lo = rational(member(member(i, "lhs", where), "lo", where), where);
      delta_hi = rational(member(member(i, "lhs", where), "hi", where), where);
    } else if (theorem == "prop1.chain" && member(member(i, "params", where), "norm", where).text == "induced") {
      const Rational lo = rational(member(member(i, "rhs", where), "lo", where), where);
      const Rational hi = rational(member(member(i, "rhs", where), "hi", where), where);
      if (!rhs_lo || lo < *rhs_lo) rhs_lo = lo;
      if (!rhs_hi || hi < *rhs_hi) rhs_hi = hi;
    }
  }
  if (delta_lo && rhs_lo && *rhs_lo > 0) f.tightness = Tightness{*delta_lo / *rhs_hi, *delta_hi / *rhs_lo, index};
  return f;
}

Json tightness_json(const Tightness& t, const CampaignSpec& spec) {
  return Json{{"task", spec.tasks[t.task].id}, {"lo", to_rational_string(t.lo)}, {"hi", to_rational_string(t.hi)}};
}

bool by_hi(const Tightness& a, const Tightness& b) { return a.hi < b.hi || (a.hi == b.hi && a.task < b.task); }

Json verdict_counts(const std::map<std::string, long>& m) {
  Json j = Json::object();
  for (const char* v : {"holds", "violated", "undecided"}) j[v] = m.count(v) ? m.at(v) : 0;
  return j;
}

}  // namespace

std::vector<std::optional<TaskTightness>> task_tightness(const CampaignSpec& spec, const std::filesystem::path& dir) {
  std::vector<std::optional<TaskTightness>> out;
  for (const auto& t : spec.tasks) {
    const TaskFacts f = read_task(dir / "tasks" / t.id / "summary.json", t.index);
    out.push_back(f.tightness ? std::optional<TaskTightness>(TaskTightness{f.tightness->lo, f.tightness->hi}) : std::nullopt);
  }
  return out;
}

std::string campaign_summary_text(const CampaignSpec& spec, const std::filesystem::path& dir) {
  std::vector<TaskFacts> facts;
  for (const auto& t : spec.tasks) facts.push_back(read_task(dir / "tasks" / t.id / "summary.json", t.index));
  Json cells = Json::array();
  std::vector<Tightness> all;
  Json violated = Json::array(), undecided = Json::array();
  for (std::size_t c = 0; c < spec.cells.size(); ++c) {
    std::map<std::string, long> pairs, counts;
    std::map<std::string, std::map<std::string, long>> results;
    std::vector<Tightness> ts;
    std::size_t n = 0;
    for (const auto& t : spec.tasks) {
      if (t.cell != c) continue;
      const TaskFacts& f = facts[t.index];
      ++n;
      ++pairs[f.pair_verdict];
      if (f.pair_verdict == "violated") violated.push_back(t.id);
      if (f.pair_verdict == "undecided") undecided.push_back(t.id);
      for (const auto& [k, v] : f.counts) counts[k] += v;
      for (const auto& [theorem, by] : f.results)
        for (const auto& [verdict, k] : by) results[theorem][verdict] += k;
      if (f.tightness) ts.push_back(*f.tightness);
    }
    Json by_result = Json::object();
    for (const auto& [theorem, by] : results) by_result[theorem] = verdict_counts(by);
    Json tight = nullptr;
    if (!ts.empty()) {
      std::sort(ts.begin(), ts.end(), by_hi);
      tight = Json{{"pairs", ts.size()},
                   {"min", tightness_json(ts.front(), spec)},
                   {"median", tightness_json(ts[(ts.size() - 1) / 2], spec)},
                   {"max", tightness_json(ts.back(), spec)}};
      all.insert(all.end(), ts.begin(), ts.end());
    }
    cells.push_back(Json{{"cell", spec.cells[c]},
                         {"tasks", n},
                         {"pairs", verdict_counts(pairs)},
                         {"counts", verdict_counts(counts)},
                         {"results", by_result},
                         {"prop1_tightness", tight}});
  }
  Json extremes = Json::object();
  if (!all.empty()) {
    std::sort(all.begin(), all.end(), by_hi);
    extremes["tightest"] = tightness_json(all.back(), spec);
    extremes["loosest"] = tightness_json(all.front(), spec);
  } else {
    extremes["tightest"] = nullptr;
    extremes["loosest"] = nullptr;
  }
  extremes["violated"] = violated;
  extremes["undecided"] = undecided;
  Json doc{{"format", "ttql-campaign-summary/1"},
           {"campaign", spec.name},
           {"spec_sha256", spec.sha256},
           {"tasks", spec.tasks.size()},
           {"tightness", "Delta / min over the proof's 6 chain orders (induced norm) of their right-hand sides"},
           {"cells", cells},
           {"extremes", extremes}};
  return dump_document(doc);
}

}  // namespace ttql
