// campaign-summary.json re-derived from the tasks' summary.json files (campaign_listing.hpp).
#include <algorithm>
#include <map>
#include <optional>

#include "campaign_listing.hpp"

namespace chk {
namespace {

Node text_node(Node::Kind kind, std::string text) { return Node{kind, std::move(text), {}, {}}; }
Node string_node(const std::string& s) { return text_node(Node::string, s); }
Node number_node(std::size_t n) { return text_node(Node::number, std::to_string(n)); }
Node object_node(std::vector<Member> members) { return Node{Node::object, "", std::move(members), {}}; }

struct Tight {
  mpq_class lo, hi;
  std::size_t task;
};

Node verdicts(const std::map<std::string, std::size_t>& m) {
  std::vector<Member> out;
  for (const char* v : {"holds", "violated", "undecided"}) out.push_back({v, number_node(m.count(v) ? m.at(v) : 0)});
  return object_node(out);
}

Node tight_node(const Tight& t, const Listing& l) {
  return object_node({{"task", string_node(l.ids[t.task])}, {"lo", string_node(show(t.lo))}, {"hi", string_node(show(t.hi))}});
}

bool by_hi(const Tight& a, const Tight& b) { return a.hi < b.hi || (a.hi == b.hi && a.task < b.task); }

struct Facts {
  std::string verdict;
  std::map<std::string, std::map<std::string, std::size_t>> results;
  std::map<std::string, std::size_t> counts;
  std::optional<Tight> tight;
};

Facts read_facts(const std::filesystem::path& file, std::size_t task) {
  const std::string p = "/tasks/" + file.parent_path().filename().string() + "/summary.json";
  const Node s = parse_json(read_file(file.string()));
  Facts f;
  const Node& pair = at(at(s, p, "counts_by_scope"), p + "/counts_by_scope", "pair");
  f.verdict = at(pair, p, "violated").text != "0" ? "violated" : at(pair, p, "undecided").text != "0" ? "undecided" : "holds";
  for (const Member& m : at(s, p, "counts").members) f.counts[m.key] += index(m.value, p + "/counts", std::uint64_t{1} << 62);
  std::optional<Interval> delta;
  std::optional<mpq_class> rhs_lo, rhs_hi;
  const auto& instances = array(at(s, p, "instances"), p + "/instances");
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const Node& n = instances[i];
    const std::string q = child(p + "/instances", i), &theorem = str_at(n, q, "theorem");
    ++f.results[theorem][str_at(n, q, "verdict")];
    if (theorem == "delta") delta = interval(at(n, q, "lhs"), q + "/lhs");
    if (theorem == "prop1.chain" && str_at(at(n, q, "params"), q + "/params", "norm") == "induced") {
      const Interval r = interval(at(n, q, "rhs"), q + "/rhs");
      if (!rhs_lo || r.lo < *rhs_lo) rhs_lo = r.lo;
      if (!rhs_hi || r.hi < *rhs_hi) rhs_hi = r.hi;
    }
  }
  if (delta && rhs_lo && *rhs_lo > 0) f.tight = Tight{delta->lo / *rhs_hi, delta->hi / *rhs_lo, task};
  return f;
}

}  // namespace

Node expected_summary(const std::filesystem::path& dir, const Listing& l) {
  std::vector<Facts> facts;
  for (std::size_t i = 0; i < l.ids.size(); ++i) facts.push_back(read_facts(dir / "tasks" / l.ids[i] / "summary.json", i));
  Node cells{Node::array, "", {}, {}}, violated{Node::array, "", {}, {}}, undecided{Node::array, "", {}, {}};
  std::vector<Tight> all;
  for (const std::string& cell : l.cells) {
    std::map<std::string, std::size_t> pairs, counts;
    std::map<std::string, std::map<std::string, std::size_t>> results;
    std::vector<Tight> ts;
    std::size_t n = 0;
    for (std::size_t i = 0; i < l.ids.size(); ++i) {
      if (l.cell_of[i] != cell) continue;
      ++n, ++pairs[facts[i].verdict];
      if (facts[i].verdict != "holds") (facts[i].verdict == "violated" ? violated : undecided).items.push_back(string_node(l.ids[i]));
      for (const auto& [k, v] : facts[i].counts) counts[k] += v;
      for (const auto& [t, by] : facts[i].results)
        for (const auto& [v, k] : by) results[t][v] += k;
      if (facts[i].tight) ts.push_back(*facts[i].tight);
    }
    std::vector<Member> by_result;
    for (const auto& [t, by] : results) by_result.push_back({t, verdicts(by)});
    Node tight = text_node(Node::null, "null");  // as parse_json gives a null
    if (!ts.empty()) {
      std::sort(ts.begin(), ts.end(), by_hi);
      tight = object_node({{"pairs", number_node(ts.size())}, {"min", tight_node(ts.front(), l)},
                           {"median", tight_node(ts[(ts.size() - 1) / 2], l)}, {"max", tight_node(ts.back(), l)}});
      all.insert(all.end(), ts.begin(), ts.end());
    }
    cells.items.push_back(object_node({{"cell", string_node(cell)}, {"tasks", number_node(n)}, {"pairs", verdicts(pairs)},
                                       {"counts", verdicts(counts)}, {"results", object_node(by_result)}, {"prop1_tightness", tight}}));
  }
  std::sort(all.begin(), all.end(), by_hi);
  const Node none = text_node(Node::null, "null");
  Node extremes = object_node({{"tightest", all.empty() ? none : tight_node(all.back(), l)},
                               {"loosest", all.empty() ? none : tight_node(all.front(), l)},
                               {"violated", violated}, {"undecided", undecided}});
  return object_node({{"format", string_node("ttql-campaign-summary/1")}, {"campaign", string_node(l.name)},
                      {"spec_sha256", string_node(l.spec_sha256)}, {"tasks", number_node(l.ids.size())},
                      {"tightness", string_node("Delta / min over the proof's 6 chain orders (induced norm) of their right-hand sides")},
                      {"cells", cells}, {"extremes", extremes}});
}

}  // namespace chk
