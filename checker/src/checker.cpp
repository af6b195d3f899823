#include "checker.hpp"

#include <algorithm>

namespace chk {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxCertificateBytes = std::size_t{1} << 30;

// The JSON files of a directory that are certificates: all but summary.json and the
// producer's ttql-manifest.json (its record of the files it wrote; not a claim).
bool is_certificate_file(const fs::path& p) {
  return p.extension() == ".json" && p.filename() != "summary.json" && p.filename() != "ttql-manifest.json";
}

// The points of a summary row's "n": an integer, or a comma list of integers and a..b.
std::vector<std::uint64_t> listed_points(const Node& n, const std::string& ptr) {
  std::vector<std::uint64_t> out;
  if (n.kind != Node::string) return {index(n, ptr, 1ull << 40)};
  std::size_t start = 0;
  while (start <= n.text.size()) {
    const std::size_t comma = std::min(n.text.find(',', start), n.text.size());
    const std::string part = n.text.substr(start, comma - start);
    const auto dots = part.find("..");
    const std::uint64_t a = index(Node{Node::number, part.substr(0, dots), {}, {}}, ptr, 1ull << 40);
    const std::uint64_t b = dots == std::string::npos ? a : index(Node{Node::number, part.substr(dots + 2), {}, {}}, ptr, 1ull << 40);
    if (b < a || b - a > 10000000 || (!out.empty() && a <= out.back())) reject(ptr, "not an ascending list of n");
    for (std::uint64_t v = a; v <= b; ++v) out.push_back(v);
    start = comma + 1;
  }
  return out;
}

// Keys each theorem's certificate must have beyond the common ones.
void check_layout(const Node& doc, const std::string& theorem) {
  std::initializer_list<const char*> common = {"format", "tool", "input", "theorem", "params", "statement",
                                                "lhs", "rhs", "verdict"};
  std::vector<const char*> required(common), optional;
  if (theorem == "qstar") {
    required.insert(required.end(), {"mdp", "same_mdp_as", "states", "actions", "gamma", "method", "policy", "q", "witness"});
    optional.push_back("reference");
  } else if (theorem == "delta") {
    required.insert(required.end(), {"lhs_from", "same_mdp", "argmax", "exact"});
  } else if (theorem == "prop1") {
    required.insert(required.end(), {"terms", "lhs_from"});
  } else if (theorem == "prop1.chain") {
    required.insert(required.end(), {"steps", "lhs_from"});
  } else if (theorem == "prop1.step") {
    required.insert(required.end(), {"lhs_from", "same_mdp", "argmax", "orders"});
  } else {
    reject("/theorem", "unknown theorem '" + theorem + "'");
  }
  for (const auto& member : doc.members) {
    const std::string& k = member.key;  // not a structured binding: clang 14 cannot capture those
    auto named = [&](const char* x) { return k == x; };
    if (std::none_of(required.begin(), required.end(), named) && std::none_of(optional.begin(), optional.end(), named))
      reject(child("", k), "unknown field");
  }
  for (const char* r : required)
    if (!find(doc, r)) reject(child("", r), "missing field");
}

bool same_tree(const Node& x, const Node& y) {
  if (x.kind != y.kind || x.text != y.text || x.items.size() != y.items.size() || x.members.size() != y.members.size())
    return false;
  for (std::size_t j = 0; j < x.items.size(); ++j)
    if (!same_tree(x.items[j], y.items[j])) return false;
  for (std::size_t j = 0; j < x.members.size(); ++j)
    if (x.members[j].key != y.members[j].key || !same_tree(x.members[j].value, y.members[j].value)) return false;
  return true;
}

// Summary rows of rates series: each names a certificate and the n it covers (an integer or
// a list "3..100,1000"), all with the row's verdict; every certificate row is covered exactly
// once. Adds each certificate row's verdict to `counts` (rows with the verdict "value" are no
// claims and are not counted).
std::vector<std::string> check_rate_rows(const fs::path& dir, const Node& rows, const std::string& ptr,
                                         std::map<std::string, std::size_t>& counts,
                                         const std::vector<std::uint64_t>* grid = nullptr) {
  if (rows.kind != Node::array) reject(ptr, "expected an array");
  std::map<std::string, std::map<std::uint64_t, std::string>> covered;  // file -> n -> verdict
  std::map<std::string, std::size_t> lemma_rows;                        // file -> rows named by (a, b)
  for (std::size_t i = 0; i < rows.items.size(); ++i) {
    const std::string rp = child(ptr, i);
    const Node& row = rows.items[i];
    expect_keys(row, rp, {"theorem", "params", "verdict", "lhs", "rhs", "file"}, {"scale"});
    const std::string& file = str(at(row, rp, "file"), child(rp, "file"));
    if (file.find('/') != std::string::npos || !is_certificate_file(file)) reject(child(rp, "file"), "not a certificate file name");
    const Node& params = at(row, rp, "params");
    const std::string& verdict = str(at(row, rp, "verdict"), child(rp, "verdict"));
    const Node* n = find(params, "n");
    if (!n) {
      ++lemma_rows[file];
      covered[file];
      continue;
    }
    const std::vector<std::uint64_t> points = listed_points(*n, child(rp, "params/n"));
    if (const Node* count = find(params, "points"); count && index(*count, child(rp, "params/points"), 1ull << 40) != points.size())
      reject(child(rp, "params/points"), "not the number of points listed");
    for (std::uint64_t v : points)
      if (!covered[file].emplace(v, verdict).second) reject(child(rp, "params/n"), "n = " + std::to_string(v) + " listed twice");
  }
  std::vector<std::string> files;
  for (auto& [file, points] : covered) {
    files.push_back(file);
    const Node cert = parse_json(read_file((dir / file).string(), kMaxCertificateBytes));
    const Node* crow = find(cert, "rows");
    if (!crow || crow->kind != Node::array) reject(ptr, file + " has no rows");
    std::size_t lemma = 0;
    for (const Node& r : crow->items) {
      const Node* v = find(r, "verdict");
      if (!v || v->kind != Node::string) reject(ptr, file + ": a row without a verdict");
      if (v->text != "value") ++counts[v->text];
      const Node* n = find(r, "n");
      if (!n) {  // lemma2 rows are keyed by (a, b), one summary row each
        ++lemma;
        continue;
      }
      const std::uint64_t at_n = index(*n, ptr, 1ull << 40);
      const auto it = points.find(at_n);
      if (it == points.end() || it->second != v->text)
        reject(ptr, file + ": row n = " + std::to_string(at_n) + " is not covered by a summary row with its verdict");
      points.erase(it);
    }
    if (!points.empty()) reject(ptr, file + ": the summary lists n = " + std::to_string(points.begin()->first) + ", which it has no row for");
    if (grid && lemma == 0) {  // the evaluated grid: the rows' n and the n outside the formula's domain
      std::vector<std::uint64_t> seen;
      for (const Node& r : crow->items) seen.push_back(index(at(r, ptr, "n"), ptr, 1ull << 40));
      if (const Node* od = find(cert, "outside_domain"); od && od->kind == Node::array)
        for (const Node& x : od->items) seen.push_back(index(x, ptr, 1ull << 40));
      std::sort(seen.begin(), seen.end());
      if (seen != *grid) reject("/rates_n_evaluated", file + " was not evaluated on exactly this grid");
    }
    if (lemma != lemma_rows[file]) reject(ptr, file + ": the summary does not list each of its (a, b) rows once");
  }
  return files;
}

// summary.json's counts: every decided instance, the rates rows included.
void check_counts(const Node& c, const std::map<std::string, std::size_t>& counts) {
  expect_keys(c, "/counts", {"holds", "violated", "undecided"});
  for (const auto& [k, n] : counts)
    if (index(at(c, "/counts", k.c_str()), child("/counts", k), 1ull << 40) != n) reject(child("/counts", k), "wrong count");
}

}  // namespace

const PairFile& Checker::pair(bool normalized) {
  if (!mdp_path_) malformed("", "this certificate needs the MDP pair: pass --mdp PAIR.json");
  auto it = pairs_.find(normalized);
  if (it == pairs_.end()) it = pairs_.emplace(normalized, load_pair(*mdp_path_, normalized)).first;
  return it->second;
}

const Checker::Loaded& Checker::verified(const fs::path& file) {
  const std::string key = fs::weakly_canonical(file).string();
  if (auto it = loaded_.find(key); it != loaded_.end()) return it->second;
  if (auto r = results_.find(key); r != results_.end())
    reject("", "depends on " + file.filename().string() + ", rejected: " + r->second.reason);
  if (std::count(in_progress_.begin(), in_progress_.end(), key)) reject("", "certificates refer to each other in a cycle");
  in_progress_.push_back(key);
  struct Pop {
    std::vector<std::string>& v;
    ~Pop() { v.pop_back(); }
  } pop{in_progress_};

  Loaded l;
  l.doc = parse_json(read_file(file.string(), kMaxCertificateBytes));
  const Node& doc = l.doc;
  if (doc.kind != Node::object) malformed("", "a certificate is a JSON object");
  const Node* format = find(doc, "format");
  if (!format || format->kind != Node::string || format->text != "ttql-cert/1")
    malformed("/format", "unsupported certificate format (this checker reads ttql-cert/1)");
  const std::string& theorem = str(at(doc, "", "theorem"), "/theorem");
  if (theorem == "thm1.audit") {
    verify_audit(doc);
    return loaded_.emplace(key, std::move(l)).first->second;
  }
  if (is_rates_theorem(theorem)) {
    expect_keys(doc, "", {"format", "tool", "theorem", "params", "statement", "definitions", "precision_bits",
                          "outside_domain", "rows", "file"});
    if (str(at(doc, "", "tool"), "/tool").rfind("ttql-certify ", 0) != 0) reject("/tool", "expected 'ttql-certify VERSION'");
    if (str(at(doc, "", "file"), "/file") != file.filename().string()) reject("/file", "not this file's name");
    verify_rates(doc, find(at(doc, "", "params"), "beta_star") ? &pair(false) : nullptr);
    return loaded_.emplace(key, std::move(l)).first->second;
  }
  check_layout(doc, theorem);
  const std::string& tool = str(at(doc, "", "tool"), "/tool");
  if (tool.rfind("ttql-certify ", 0) != 0) reject("/tool", "expected 'ttql-certify VERSION'");
  str(at(doc, "", "statement"), "/statement");
  const Node& input = at(doc, "", "input");
  expect_keys(input, "/input", {"sha256", "name", "normalized"});
  const PairFile& p = pair(boolean(at(input, "/input", "normalized"), "/input/normalized"));
  if (str(at(input, "/input", "sha256"), "/input/sha256") != p.sha256)
    reject("/input/sha256", "not the SHA-256 of the MDP file given (" + p.sha256 + ")");
  if (str(at(input, "/input", "name"), "/input/name") != p.name) reject("/input/name", "not the pair's name");
  l.lhs = check_sides_and_verdict(doc);

  const fs::path dir = file.parent_path();
  Context ctx{p,
              [&](const std::string& name, const std::string& ptr) -> const QStar& {
                const Loaded& dep = dependency(dir, name, ptr);
                if (!dep.qstar) reject(ptr, name + " is not a qstar certificate");
                return *dep.qstar;
              },
              [&](const std::string& ptr) {
                const Loaded& dep = dependency(dir, "delta.json", ptr);
                if (str(at(dep.doc, "", "theorem"), "/theorem") != "delta") reject(ptr, "delta.json is not a delta certificate");
                return *dep.lhs;
              }};
  if (theorem == "qstar") l.qstar = verify_qstar(doc, p);
  else if (theorem == "delta") verify_delta(doc, ctx);
  else if (theorem == "prop1") verify_prop1(doc, ctx);
  else if (theorem == "prop1.chain") verify_chain(doc, ctx);
  else verify_step(doc, ctx);
  return loaded_.emplace(key, std::move(l)).first->second;
}

const Checker::Loaded& Checker::dependency(const fs::path& dir, const std::string& name, const std::string& ptr) {
  if (name.empty() || name.find('/') != std::string::npos) reject(ptr, "must name a file in the same directory");
  try {
    return verified(dir / name);
  } catch (const Failure& f) {
    throw Failure{f.code, ptr, "depends on " + name + ", which fails: " + (f.pointer.empty() ? "" : f.pointer + ": ") + f.reason};
  }
}

Result Checker::check(const fs::path& file) {
  const std::string key = fs::weakly_canonical(file).string();
  if (auto r = results_.find(key); r != results_.end()) return r->second;
  Result result;  // starts as "not verified"
  try {
    verified(file);
    result.verified = true;  // the one place where a certificate becomes verified
    result.code = 0;
  } catch (const Failure& f) {
    result = Result{false, f.code, f.pointer, f.reason};
  } catch (const std::exception& e) {
    result = Result{false, 2, "", std::string("unreadable: ") + e.what()};
  }
  if (!result.verified) results_[key] = result;
  return result;
}

void Checker::verify_summary(const fs::path& dir) {
  const Node doc = parse_json(read_file((dir / "summary.json").string(), kMaxCertificateBytes));
  if (doc.kind != Node::object) malformed("", "summary.json is a JSON object");
  const Node* format = find(doc, "format");
  if (!format || format->kind != Node::string || format->text != "ttql-cert/1") malformed("/format", "unsupported format");
  std::vector<std::string> rate_files;
  if (!find(doc, "input")) {  // a summary of ttql-certify rates
    expect_keys(doc, "", {"format", "tool", "precision_bits", "counts", "violations", "instances"});
    std::map<std::string, std::size_t> counts{{"holds", 0}, {"violated", 0}, {"undecided", 0}};
    rate_files = check_rate_rows(dir, at(doc, "", "instances"), "/instances", counts);
    check_counts(at(doc, "", "counts"), counts);
    std::sort(rate_files.begin(), rate_files.end());
    std::vector<std::string> present;
    for (const auto& e : fs::directory_iterator(dir))
      if (is_certificate_file(e.path())) present.push_back(e.path().filename().string());
    std::sort(present.begin(), present.end());
    if (rate_files != present) reject("/instances", "does not list exactly the certificates in the directory");
    return;
  }
  expect_keys(doc, "", {"format", "tool", "input", "assumptions", "counts", "instances"}, {"rates_n_evaluated", "rates", "skipped"});
  if (const Node* skipped = find(doc, "skipped")) {  // informational: checks the producer did not make
    if (skipped->kind != Node::array) reject("/skipped", "expected an array");
    for (std::size_t i = 0; i < skipped->items.size(); ++i) {
      expect_keys(skipped->items[i], child("/skipped", i), {"check", "reason"});
      str(at(skipped->items[i], child("/skipped", i), "check"), child(child("/skipped", i), "check"));
      str(at(skipped->items[i], child("/skipped", i), "reason"), child(child("/skipped", i), "reason"));
    }
  }
  std::map<std::string, std::size_t> counts{{"holds", 0}, {"violated", 0}, {"undecided", 0}};
  std::vector<std::uint64_t> grid;
  if (const Node* g = find(doc, "rates_n_evaluated")) grid = listed_points(*g, "/rates_n_evaluated");
  if (const Node* rates = find(doc, "rates"))
    rate_files = check_rate_rows(dir, *rates, "/rates", counts, find(doc, "rates_n_evaluated") ? &grid : nullptr);
  const Node& input = at(doc, "", "input");
  expect_keys(input, "/input", {"sha256", "name", "normalized"});
  const PairFile& p = pair(boolean(at(input, "/input", "normalized"), "/input/normalized"));
  if (str(at(input, "/input", "sha256"), "/input/sha256") != p.sha256) reject("/input/sha256", "not this MDP file's hash");
  const Node& as = at(doc, "", "assumptions");
  expect_keys(as, "/assumptions", {"rewards_in_unit_interval", "affects", "unaffected"});
  const Node& unit = at(as, "/assumptions", "rewards_in_unit_interval");
  expect_keys(unit, "/assumptions/rewards_in_unit_interval", {"source", "target"});
  auto in_unit = [](const Mdp& m) { return std::all_of(m.r.begin(), m.r.end(), [](auto& x) { return x >= 0 && x <= 1; }); };
  if (boolean(at(unit, "", "source"), "/assumptions/rewards_in_unit_interval/source") != in_unit(p.source) ||
      boolean(at(unit, "", "target"), "/assumptions/rewards_in_unit_interval/target") != in_unit(p.target))
    reject("/assumptions/rewards_in_unit_interval", "wrong");
  const Node& rows = at(doc, "", "instances");
  if (rows.kind != Node::array) reject("/instances", "expected an array");
  std::vector<std::string> listed;
  for (std::size_t i = 0; i < rows.items.size(); ++i) {
    const std::string rp = child("/instances", i);
    const Node& row = rows.items[i];
    expect_keys(row, rp, {"theorem", "params", "verdict", "lhs", "rhs", "file"});
    const std::string& file = str(at(row, rp, "file"), child(rp, "file"));
    if (file.find('/') != std::string::npos || !is_certificate_file(file)) reject(child(rp, "file"), "not a certificate file name");
    listed.push_back(file);
    const Node cert = parse_json(read_file((dir / file).string(), kMaxCertificateBytes));
    for (const char* k : {"theorem", "params", "verdict", "lhs", "rhs"})
      if (!find(cert, k) || !same_tree(at(row, rp, k), *find(cert, k))) reject(child(rp, k), "differs from " + file);
    const std::string& v = str(at(row, rp, "verdict"), child(rp, "verdict"));
    if (!counts.count(v)) reject(child(rp, "verdict"), "unknown verdict");
    ++counts[v];
  }
  std::vector<std::string> present;
  for (const auto& e : fs::directory_iterator(dir))
    if (is_certificate_file(e.path())) present.push_back(e.path().filename().string());
  std::sort(present.begin(), present.end());
  std::vector<std::string> sorted = listed;
  sorted.insert(sorted.end(), rate_files.begin(), rate_files.end());
  std::sort(sorted.begin(), sorted.end());
  if (sorted != present) reject("/instances", "does not list exactly the certificates in the directory");
  check_counts(at(doc, "", "counts"), counts);
}

std::vector<std::pair<std::string, Result>> Checker::check_directory(const fs::path& dir) {
  std::vector<std::pair<std::string, Result>> out;
  Result summary;
  try {
    verify_summary(dir);
    summary.verified = true;
    summary.code = 0;
  } catch (const Failure& f) {
    summary = Result{false, f.code, f.pointer, f.reason};
  } catch (const std::exception& e) {
    summary = Result{false, 2, "", std::string("unreadable: ") + e.what()};
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (is_certificate_file(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) out.emplace_back(f.string(), check(f));
  out.emplace_back((dir / "summary.json").string(), summary);
  return out;
}

}  // namespace chk
