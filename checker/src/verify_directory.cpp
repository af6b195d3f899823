// Rule 12: summary.json and the directory around it: every summary row bound to its certificate,
// field for field, and (a pair run) the directory holding exactly the pair's instances.
#include <algorithm>
#include <optional>
#include <set>

#include "checker.hpp"
#include "limits.hpp"

namespace chk {
namespace fs = std::filesystem;

namespace {

std::string dashed(std::string s) {
  std::replace(s.begin(), s.end(), ',', '-');
  return s;
}

Node instance(const std::string& theorem, std::initializer_list<std::pair<const char*, std::string>> params) {
  Node p{Node::object, "", {}, {}};
  for (const auto& [k, v] : params) p.members.push_back(Member{k, Node{Node::string, v, {}, {}}});
  return Node{
      Node::object, "", {Member{"theorem", Node{Node::string, theorem, {}, {}}}, Member{"params", std::move(p)}}, {}};
}

using CertLookup = std::function<const Node&(const std::string& file, const std::string& ptr)>;

// A rates certificate's rows by their n ranges, or by (a, b, part) for lemma2 (the
// certificate is verified: ranges ascending and disjoint, (a, b, part) unique).
struct RowIndex {
  NRanges n;
  std::map<std::string, std::size_t> lemma;
  explicit RowIndex(const Node& cert) {
    const auto& rows = at(cert, "", "rows").items;
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (!find(rows[k], "a"))
        n.push_back(row_range(rows[k], ""));
      else
        lemma[key(rows[k])] = k;
  }
  static std::string key(const Node& x) {
    return find(x, "a")->text + ":" + find(x, "b")->text + ":" + find(x, "part")->text;
  }
};

}  // namespace

std::string canonical_ranges(const NRanges& ranges) {
  std::string out;
  auto add = [&](const std::string& t) { out += (out.empty() ? "" : ",") + t; };
  for (std::size_t i = 0; i < ranges.size();) {
    std::uint64_t first = ranges[i].first, last = ranges[i].second;
    for (++i; i < ranges.size() && ranges[i].first == last + 1; ++i) last = ranges[i].second;
    if (last >= first + 2) add(std::to_string(first) + ".." + std::to_string(last));
    else for (std::uint64_t v = first; v <= last; ++v) add(std::to_string(v));
  }
  return out;
}

NRanges n_ranges(const Node& n, const std::string& ptr) {
  if (n.kind != Node::string) {
    const std::uint64_t v = index(n, ptr, kMaxN + 1);
    if (v < 1) reject(ptr, "n >= 1");
    return {{v, v}};
  }
  NRanges out;
  std::uint64_t count = 0;
  auto number = [&](const std::string& t) { return index(Node{Node::number, t, {}, {}}, ptr, kMaxN + 1); };
  for (std::size_t start = 0; start <= n.text.size();) {
    const std::size_t comma = std::min(n.text.find(',', start), n.text.size());
    const std::string part = n.text.substr(start, comma - start);
    const auto dots = part.find("..");
    const std::uint64_t a = number(part.substr(0, dots)), b = dots == std::string::npos ? a : number(part.substr(dots + 2));
    if (a < 1 || b < a || (!out.empty() && a <= out.back().second)) reject(ptr, "not an ascending list of n >= 1");
    if (b - a >= kMaxGridN - count) beyond_limit(ptr, "at most " + std::to_string(kMaxGridN) + " n in a grid");
    count += b - a + 1;
    if (!out.empty() && out.back().second + 1 == a) out.back().second = b;
    else out.emplace_back(a, b);
    start = comma + 1;
  }
  if (canonical_ranges(out) != n.text) reject(ptr, "not in the canonical form " + canonical_ranges(out).substr(0, 100));
  return out;
}

namespace {

// Which rows of a rates certificate a summary row claims, as [first, last]: consecutive rows
// of the certificate whose n together are exactly the n it lists (an integer, or a list of at
// least two); a lemma2 row claims its (a, b, part) row.
std::pair<std::size_t, std::size_t> claimed_rows(const Node& params, const std::string& pp, const RowIndex& rows,
                                                 const std::string& file) {
  if (!find(params, "n")) {
    expect_keys(params, pp, {"a", "b", "part"});
    for (const char* k : {"a", "b", "part"})
      if (at(params, pp, k).kind != (k[0] == 'p' ? Node::string : Node::number)) reject(child(pp, k), "wrong kind");
    const auto it = rows.lemma.find(RowIndex::key(params));
    if (it == rows.lemma.end()) reject(pp, "names no row of " + file);
    return {it->second, it->second};
  }
  const Node& n = at(params, pp, "n");
  const NRanges listed = n_ranges(n, child(pp, "n"));
  std::uint64_t points = 0;
  for (const auto& [a, b] : listed) points += b - a + 1;
  if (n.kind == Node::string && points < 2) reject(child(pp, "n"), "a single n is written as an integer");
  if (index(at(params, pp, "points"), child(pp, "points"), kMaxN) != points)
    reject(child(pp, "points"), "not the number of n listed");
  const auto start = std::lower_bound(rows.n.begin(), rows.n.end(), std::pair{listed[0].first, std::uint64_t{0}});
  if (start == rows.n.end() || start->first != listed[0].first)
    reject(child(pp, "n"), file + " has no row starting at n = " + std::to_string(listed[0].first));
  const std::size_t first = static_cast<std::size_t>(start - rows.n.begin());
  std::size_t last = first;
  while (last + 1 < rows.n.size() && rows.n[last].second < listed.back().second) ++last;
  if (canonical_ranges(NRanges(rows.n.begin() + static_cast<std::ptrdiff_t>(first),
                               rows.n.begin() + static_cast<std::ptrdiff_t>(last) + 1)) != canonical_ranges(listed))
    reject(child(pp, "n"), "the n listed are not those of consecutive rows of " + file);
  return {first, last};
}

// Summary rows of rates series: theorem and params as in the certificate, verdict that of
// every row claimed, scale their largest, lhs and rhs their hull (each row brought to that
// scale: contained, and equal to the hull when no row needed rescaling); every certificate row
// claimed exactly once. Counts each claimed row's verdict but "value" (a value, not a claim).
void bind_rate_rows(const Node& rows, const std::string& ptr, const CertLookup& cert, std::set<std::string>& listed,
                    std::map<std::string, std::uint64_t>& counts) {
  std::map<std::string, std::pair<RowIndex, std::vector<bool>>> claimed;
  for (std::size_t i = 0; i < array(rows, ptr).size(); ++i) {
    const std::string rp = child(ptr, i), pp = child(rp, "params");
    const Node& row = rows.items[i];
    expect_keys(row, rp, {"theorem", "params", "verdict", "lhs", "rhs", "file"}, {"scale"});
    const std::string& file = str_at(row, rp, "file");
    const Node& c = cert(file, child(rp, "file"));
    if (!is_rates_theorem(str_at(c, "", "theorem")) || str_at(row, rp, "theorem") != str_at(c, "", "theorem"))
      reject(child(rp, "theorem"), "differs from " + file);
    const Node &params = at(row, rp, "params"), &cp = at(c, "", "params");
    if (str_at(c, "", "theorem") != "lemma2") {
      expect_keys(params, pp, {"gamma_beta", "n", "points", "form"}, {"beta_star"});
      for (const char* k : {"gamma_beta", "form", "beta_star"})
        if (!find(params, k) != !find(cp, k) || (find(params, k) && !(*find(params, k) == *find(cp, k))))
          reject(child(pp, k), "differs from " + file);
    } else if (find(params, "n")) {
      reject(child(pp, "n"), "a lemma2 row is named by a, b and part");
    }
    const auto& crows = at(c, "", "rows").items;
    auto it = claimed.find(file);
    if (it == claimed.end()) it = claimed.try_emplace(file, RowIndex(c), std::vector<bool>(crows.size(), false)).first;
    auto& [index_of, flags] = it->second;
    const auto [first, last] = claimed_rows(params, pp, index_of, file);
    std::uint64_t scale = 0;
    for (std::size_t k = first; k <= last; ++k) scale = std::max(scale, scale_of(crows[k], ""));
    if (scale_of(row, rp) != scale) reject(child(rp, "scale"), "not the largest scale of the rows it claims");
    const Interval l = bounded(interval(at(row, rp, "lhs"), child(rp, "lhs")), child(rp, "lhs")),
                   r = bounded(interval(at(row, rp, "rhs"), child(rp, "rhs")), child(rp, "rhs"));
    Interval hl = interval(at(crows[first], "", "lhs"), ""), hr = interval(at(crows[first], "", "rhs"), "");
    bool rescaled = false;
    for (std::size_t k = first; k <= last; ++k) {
      if (flags[k]) reject(pp, "claims a row of " + file + " that another summary row claims");
      flags[k] = true;
      if (!(at(crows[k], "", "verdict") == at(row, rp, "verdict")))
        reject(child(rp, "verdict"), "differs from a row it claims in " + file);
      if (const std::string& v = str_at(crows[k], "", "verdict"); v != "value")  // every n of a range row
        counts[v] += find(crows[k], "a") ? 1 : row_range(crows[k], "").second - row_range(crows[k], "").first + 1;
      const Interval lk = interval(at(crows[k], "", "lhs"), ""), rk = interval(at(crows[k], "", "rhs"), "");
      const std::uint64_t extra = scale - scale_of(crows[k], "");
      rescaled = rescaled || extra;
      for (const auto& [own, sum] : {std::pair{&lk, &l}, {&rk, &r}})
        if (compare_scaled(own->lo, extra, sum->lo) < 0 || compare_scaled(own->hi, extra, sum->hi) > 0)
          reject(rp, "lhs and rhs must contain every row it claims in " + file);
      hl = {std::min(hl.lo, lk.lo), std::max(hl.hi, lk.hi)}, hr = {std::min(hr.lo, rk.lo), std::max(hr.hi, rk.hi)};
    }
    if (!rescaled && (!(l == hl) || !(r == hr)))
      reject(rp, "lhs and rhs must be the hull of the rows it claims in " + file);
    listed.insert(file);
  }
  for (const auto& [file, entry] : claimed)
    if (const auto k = std::find(entry.second.begin(), entry.second.end(), false); k != entry.second.end())
      reject(ptr, file + ": row " + std::to_string(k - entry.second.begin()) + " is not covered by a summary row");
}

// A summary's counts `c` (at ptr): each verdict's number of decided instances.
void check_counts(const Node& c, const std::string& ptr, const std::map<std::string, std::uint64_t>& counts) {
  expect_keys(c, ptr, {"holds", "violated", "undecided"});
  for (const char* k : {"holds", "violated", "undecided"})
    if (index(at(c, ptr, k), child(ptr, k), kMaxN) != (counts.count(k) ? counts.at(k) : 0))
      reject(child(ptr, k), "wrong count");
}

std::string difference(const std::set<std::string>& want, const std::set<std::string>& have) {  // for messages
  std::string out;
  std::size_t count = 0;
  for (const auto& f : want)
    if (!have.count(f) && ++count <= 5) out += (out.empty() ? "" : ", ") + shown(f, 100);
  return count > 5 ? out + " and " + std::to_string(count - 5) + " more" : count ? out : "none";
}

// The certificates a pair run writes (docs/certificate-spec.md, "Files"), rates aside.
std::set<std::string> pair_instances(const PairFile& p) {
  std::set<std::string> out{"qstar-source.json", "qstar-target.json", "delta.json"};
  for (Corner c : all_corners()) {  // one auxiliary Q* per distinct MDP that is neither M1 nor M2
    const Corner first =
        *std::find_if(all_corners().begin(), all_corners().end(), [&](Corner d) { return same_mdp(p, c, d); });
    if (first == c && !same_mdp(p, c, {0, 0, 0}) && !same_mdp(p, c, {1, 1, 1}))
      out.insert(file_name_for(instance("qstar", {{"mdp", "auxiliary"}, {"corner", label(c)}})));
  }
  const char* sides[] = {"source", "target"};
  for (const char* norm : {"induced", "entrywise"}) {
    for (const char* gp : sides)
      for (const char* gpp : sides)
        for (const char* rp : sides)
          for (const char* rpp : sides)
            out.insert(file_name_for(
                instance("prop1", {{"gamma_p", gp}, {"gamma_pp", gpp}, {"r_p", rp}, {"r_pp", rpp}, {"norm", norm}})));
    for (const char* order : all_orders())
      out.insert(file_name_for(instance("prop1.chain", {{"order", order}, {"norm", norm}})));
    for (const char* component : {"r", "P", "gamma"})
      for (Corner from : all_corners())
        if (!(flipped(from, component) == from) && (norm == std::string("induced") || component == std::string("P")))
          out.insert(
              file_name_for(instance("prop1.step", {{"component", component}, {"from", label(from)}, {"norm", norm}})));
  }
  return out;
}

}  // namespace

std::string file_name_for(const Node& doc) {
  const std::string& t = str_at(doc, "", "theorem");
  const Node& p = at(doc, "", "params");
  auto s = [&](const char* key) { return str_at(p, "/params", key); };
  auto side = [&](const char* key) { return s(key) == "source" ? "1" : s(key) == "target" ? "2" : "?"; };
  if (t == "qstar") return "qstar-" + (s("mdp") == "auxiliary" ? dashed(s("corner")) : s("mdp")) + ".json";
  if (t == "delta") return "delta.json";
  if (t == "prop1")
    return std::string("prop1-g") + side("gamma_p") + "-g" + side("gamma_pp") + "-r" + side("r_p") + "-r" +
           side("r_pp") + "-" + s("norm") + ".json";
  if (t == "prop1.chain") return "prop1.chain-" + dashed(s("order")) + "-" + s("norm") + ".json";
  if (t == "prop1.step")
    return "prop1.step-" + s("component") + "-" + dashed(s("from")) + (s("component") == "P" ? "-" + s("norm") : "") +
           ".json";
  if (!is_rates_theorem(t)) return "";
  std::string form = s("form"), c = s("gamma_beta");
  std::replace(form.begin(), form.end(), '/', '_');
  std::replace(c.begin(), c.end(), '/', '_');
  if (c.size() > 64) c = c.substr(0, 40) + "-" + sha256_hex(s("gamma_beta")).substr(0, 16);  // names under 255 bytes
  return t + "-" + form + (c == "-" ? "" : "-c" + c) + ".json";
}

void Checker::verify_summary(const fs::path& dir, const std::vector<std::string>& present) {
  const Node doc = parse_json(read_file((dir / "summary.json").string()));
  expect_format(doc);
  const CertLookup cert = [&](const std::string& file, const std::string& ptr) -> const Node& {
    if (!std::binary_search(present.begin(), present.end(), file))
      reject(ptr, "names no certificate of this directory");
    return dependency(dir, file, ptr).doc;
  };
  const bool pair_run = find(doc, "input") != nullptr;
  std::set<std::string> listed;
  std::map<std::string, std::uint64_t> pair_counts, paper_counts, counts;  // the pair's rows, the rates rows, all
  std::map<std::string, std::size_t> rows;                                 // the pair's rows by theorem
  if (!pair_run) {  // ttql-certify rates
    expect_keys(doc, "", {"format", "tool", "precision_bits", "counts", "violations", "instances"});
    bind_rate_rows(at(doc, "", "instances"), "/instances", cert, listed, paper_counts);
    array(at(doc, "", "violations"), "/violations"),
        index(at(doc, "", "precision_bits"), "/precision_bits", kMaxN);  // informational
  } else {
    expect_keys(doc, "", {"format", "tool", "input", "assumptions", "counts", "counts_by_scope", "coverage", "instances", "rates"},
                {"rates_n_evaluated", "skipped", "normalization", "choices"});
    for (std::size_t i = 0; i < array(at(doc, "", "instances"), "/instances").size(); ++i) {
      const std::string rp = child("/instances", i);
      const Node& row = at(doc, "", "instances").items[i];
      expect_keys(row, rp, {"theorem", "params", "verdict", "lhs", "rhs", "file"});
      const std::string& file = str_at(row, rp, "file");
      const Node& c = cert(file, child(rp, "file"));
      if (is_rates_theorem(str_at(c, "", "theorem")))
        reject(child(rp, "file"), "rates certificates are summarised in /rates");
      for (const char* k : {"theorem", "params", "verdict", "lhs", "rhs"})
        if (!(at(row, rp, k) == at(c, "", k))) reject(child(rp, k), "differs from " + file);
      if (!listed.insert(file).second) reject(child(rp, "file"), "lists " + file + " twice");
      ++pair_counts[str_at(row, rp, "verdict")], ++rows[str_at(row, rp, "theorem")];
    }
    bind_rate_rows(at(doc, "", "rates"), "/rates", cert, listed, paper_counts);
    const Node& by = at(doc, "", "counts_by_scope");
    expect_keys(by, "/counts_by_scope", {"pair", "paper"});
    check_counts(at(by, "/counts_by_scope", "pair"), "/counts_by_scope/pair", pair_counts);
    check_counts(at(by, "/counts_by_scope", "paper"), "/counts_by_scope/paper", paper_counts);
  }
  for (const auto* scope : {&pair_counts, &paper_counts})
    for (const auto& [verdict, n] : *scope) counts[verdict] += n;
  check_counts(at(doc, "", "counts"), "/counts", counts);
  const std::set<std::string> files(present.begin(), present.end());
  if (listed != files)
    reject("/instances",
           "does not list exactly the certificates in the directory: not listed: " + difference(files, listed));
  if (!pair_run) return;

  // A pair run: the pair, then exactly its instances, all about this input.
  const Node& input = at(doc, "", "input");
  const PairFile& p = pair(input, "/input", true);
  for (const auto& f : files)
    if (const Node* in = find(cert(f, "/input"), "input"); !in || !(*in == input))
      reject("/input", f + " is not about this input");
  const Node& as = at(doc, "", "assumptions");  // affects, unaffected: informational
  expect_keys(as, "/assumptions", {"rewards_in_unit_interval", "affects", "unaffected"});
  array(at(as, "/assumptions", "affects"), "/assumptions/affects"),
      array(at(as, "/assumptions", "unaffected"), "/assumptions/unaffected");
  const std::string up = "/assumptions/rewards_in_unit_interval";
  expect_keys(at(as, "/assumptions", "rewards_in_unit_interval"), up, {"source", "target"});
  for (const auto& [side, m] : {std::pair{"source", &p.source}, {"target", &p.target}})
    if (boolean(at(at(as, "", "rewards_in_unit_interval"), up, side), child(up, side)) !=
        (min_max(m->r).first >= 0 && min_max(m->r).second <= 1))
      reject(child(up, side), "wrong");

  // What --normalize did, re-derived from the pair: present exactly when the run normalized.
  const bool normalized = boolean(at(input, "/input", "normalized"), "/input/normalized");
  if (const Node* nz = find(doc, "normalization"); (nz != nullptr) != normalized) {
    reject("/normalization", normalized ? "missing: the run normalized the pair" : "present, but the run did not normalize");
  } else if (nz) {
    const std::string np = "/normalization";
    expect_keys(*nz, np, {"rows_rescaled", "largest_deviation", "tolerance"});
    if (index(at(*nz, np, "rows_rescaled"), child(np, "rows_rescaled"), kMaxN) != p.source.rescaled_rows + p.target.rescaled_rows)
      reject(child(np, "rows_rescaled"), "wrong: the pair has " + std::to_string(p.source.rescaled_rows + p.target.rescaled_rows) +
                                             " rows whose sum is not 1");
    const mpq_class largest = std::max(p.source.largest_deviation, p.target.largest_deviation);
    if (rational(at(*nz, np, "largest_deviation"), child(np, "largest_deviation")) != largest)
      reject(child(np, "largest_deviation"), "wrong: the largest |sum - 1| of the pair's rows is " + show(largest));
    if (rational(at(*nz, np, "tolerance"), child(np, "tolerance")) < largest)
      reject(child(np, "tolerance"), "below the largest |sum - 1| of a rescaled row");
  }

  // The choice sets, re-derived from the pair: present exactly when some state has fewer.
  if (const Node* ch = find(doc, "choices"); (ch != nullptr) != !p.source.k.empty()) {
    reject("/choices", ch ? "present, but every state of the pair has all its choices" : "missing: the pair is ragged");
  } else if (ch) {
    std::uint64_t fewer = 0;
    for (std::size_t s = 0; s < p.source.S; ++s) fewer += p.source.choices(s) < p.source.A;
    expect_keys(*ch, "/choices", {"states_with_fewer", "real_pairs", "padded_pairs"});
    for (const auto& [key, value] : {std::pair{"states_with_fewer", fewer}, {"real_pairs", p.source.real_pairs()},
                                     {"padded_pairs", std::uint64_t{p.source.S * p.source.A}}})
      if (index(at(*ch, "/choices", key), child("/choices", key), kMaxN) != value)
        reject(child("/choices", key), "wrong: the pair has " + std::to_string(value));
  }

  std::set<std::string> expected = pair_instances(p), skipped, explained;  // skipped: checks not made
  if (const Node* list = find(doc, "skipped"))
    for (std::size_t i = 0; i < array(*list, "/skipped").size(); ++i) {
      const std::string sp = child("/skipped", i);
      expect_keys(list->items[i], sp, {"check", "reason"}), str_at(list->items[i], sp, "reason");
      if (!skipped.insert(str_at(list->items[i], sp, "check")).second) reject(child(sp, "check"), "listed twice");
    }
  if (!std::includes(files.begin(), files.end(), expected.begin(), expected.end()))
    reject("", "not the complete set of the pair's instances: missing " + difference(expected, files));
  // The reference value iteration of the source and target Q* (one, if they are the same MDP): present
  // unless the summary lists it as skipped. Informational, not a claim.
  for (const char* role : {"source", "target"}) {
    const std::string vi = std::string("value-iteration reference of the ") +
                           (same_mdp(p, {0, 0, 0}, {1, 1, 1}) ? "source" : role),
                      q = std::string("qstar-") + role + ".json";
    if (!find(cert(q, "/skipped"), "reference") != (skipped.count(vi) > 0))
      reject("/skipped", q + (skipped.count(vi) ? " has a reference, yet the summary lists '" + vi + "'"
                                                : " has no reference, and the summary does not list '" + vi + "'"));
    explained.insert(vi);
  }
  // The rates series: with rates_n_evaluated, seven for every beta* origin's c (re-derived; a c
  // above 10^15 listed as skipped instead) and every given beta*'s, all on exactly that n grid.
  std::vector<std::string> cs;
  std::string grid;
  NRanges grid_n;
  std::set<std::string> origins;  // of the rates certificates present
  if (const Node* g = find(doc, "rates_n_evaluated")) {
    grid = canonical_ranges(grid_n = n_ranges(*g, "/rates_n_evaluated"));
    Context ctx = context(dir, p);
    const mpq_class c_max(mpz_class("1000000000000000"));
    for (const auto& [value, origin] : rate_origins(ctx)) {
      const std::string check = "rates results for beta* " + origin;
      if ((value > c_max) != (skipped.count(check) > 0))
        reject("/skipped", value > c_max ? "c = gamma * beta* (" + origin + ") is above 10^15: '" + check + "' must be listed"
                                         : "lists '" + check + "', but c = " + show(value).substr(0, 100) +
                                               " is at most 10^15: its rates results are due");
      if (value <= c_max) cs.push_back(show(value));
      explained.insert(check);
    }
    explained.insert("rates results for beta* given");  // the run's --beta: not derivable
  }
  for (const auto& f : files) {
    const Node& c = cert(f, "/rates");
    if (!is_rates_theorem(str_at(c, "", "theorem"))) continue;
    if (!find(doc, "rates_n_evaluated")) reject("/rates_n_evaluated", "missing field: " + f + " is a rates certificate");
    const std::string& origin = *origins.insert(str_at(at(c, "", "params"), "/params", "beta_star")).first;
    if (origin == "given") cs.push_back(str_at(at(c, "", "params"), "/params", "gamma_beta"));
    // The certificate's rows and outside_domain cover exactly its params.n (rule 13).
    if (str_at(at(c, "", "params"), "/params", "n") != grid)
      reject("/rates_n_evaluated", f + " is not evaluated on exactly this n grid");
  }
  for (const auto& c : cs)
    for (const auto& [theorem, form] : {std::pair{"thm3", "middle"},
                                        {"thm3", "final"},
                                        {"thm2", "printed"},
                                        {"thm2", "intermediate"},
                                        {"corollary", "constant"},
                                        {"thm1", "rhs"},
                                        {"thm1", "corrected"}})
      expected.insert(file_name_for(instance(theorem, {{"gamma_beta", c}, {"form", form}})));
  if (expected != files)
    reject("", "not the complete set of the pair's instances: missing " + difference(expected, files) + "; extra " +
                   difference(files, expected));
  for (const auto& check : skipped)
    if (!explained.count(check)) reject("/skipped", "'" + shown(check, 100) + "' is no check of this pair run");

  // coverage: texts re-derived from the fields bound above (spec, "summary.json").
  std::vector<std::string> evaluated{"Q* of the 8 corners' distinct MDPs (" + std::to_string(rows["qstar"]) +
                                     "), Delta, Proposition 1 (" + std::to_string(rows["prop1"]) + "), chains (" +
                                     std::to_string(rows["prop1.chain"]) + "), steps (" +
                                     std::to_string(rows["prop1.step"]) + ")"},
      not_evaluated;
  if (find(doc, "rates_n_evaluated")) {
    std::string names;
    for (const auto& o : origins) names += (names.empty() ? "" : ", ") + o;
    evaluated.push_back("rates for beta* " + names + " on n = " + grid);
    NRanges outside;  // the default grid's n (1..100, 10^3..10^6) not evaluated
    for (std::uint64_t n = 1; n <= 1000000; n = n < 100 ? n + 1 : n == 100 ? 1000 : 10 * n)
      if (const auto after = std::upper_bound(grid_n.begin(), grid_n.end(), std::pair{n, ~std::uint64_t{0}});
          after == grid_n.begin() || std::prev(after)->second < n)
        outside.emplace_back(n, n);
    if (!outside.empty())
      not_evaluated.push_back("rates at n = " + canonical_ranges(outside) + " of the default grid (--rates-n)");
  } else {
    not_evaluated.push_back("rates (--no-rates)");
  }
  const std::string rates_check = "rates results for beta* ";
  for (const auto& check : skipped)  // in the order of their texts
    not_evaluated.push_back(check.rfind(rates_check, 0) == 0
                                ? "rates for beta* " + check.substr(rates_check.size()) + ": c above 10^15"
                                : check + " (--vi-budget)");
  not_evaluated.push_back("Theorem 1 audit (ttql-certify audit)");
  const Node& cov = at(doc, "", "coverage");
  expect_keys(cov, "/coverage", {"evaluated", "not_evaluated"});
  std::string line = "covers: ";
  for (const auto& [key, want] : {std::pair{"evaluated", &evaluated}, {"not_evaluated", &not_evaluated}}) {
    const std::string kp = child("/coverage", key);
    const auto& have = array(at(cov, "/coverage", key), kp);
    for (std::size_t i = 0; i < std::max(have.size(), want->size()); ++i) {
      if (i >= want->size()) reject(child(kp, i), "not a text of this run's coverage");
      if (i >= have.size() || have[i].kind != Node::string || have[i].text != (*want)[i])
        reject(child(kp, i), "must be '" + shown((*want)[i], 300) + "'");
      line += (i ? "; " : key[0] == 'n' ? "; not evaluated: " : "") + (*want)[i];
    }
  }
  coverage.emplace_back(dir.string(), line);
}

}  // namespace chk
