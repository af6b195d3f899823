// The checker re-decides what rests on Q* (spec rules 5b, 8b, 8c): a true but weaker directory
// (a widened Q*, with Delta and every verdict re-derived to match) is rejected. The forgeries
// are built here from the committed certificates, as a forger would, and each control (the
// same forgery without the weakened verdict) verifies, so the rejection is the rule's.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <gmpxx.h>
#include <nlohmann/json.hpp>
#include <stdlib.h>

#include "checker.hpp"
#include "limits.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

const std::string kSource = TTQL_SOURCE_DIR;

struct Forgery {  // certs/<name> copied into a temp directory of its own
  fs::path root, dir;
  std::string mdp;
  explicit Forgery(const std::string& name) : mdp(kSource + "/examples/" + name + ".json") {
    std::string tmpl = (fs::temp_directory_path() / "ttql-redecide-XXXXXX").string();
    REQUIRE(mkdtemp(tmpl.data()) != nullptr);
    root = tmpl, dir = root / name;
    fs::copy(kSource + "/certs/" + name, dir);
  }
  ~Forgery() { fs::remove_all(root); }
  Json read(const std::string& f) const {
    std::ifstream in(dir / f);
    return Json::parse(in);
  }
  void write(const std::string& f, const Json& j) const { std::ofstream(dir / f) << j.dump(1) << "\n"; }
  chk::Result check(const std::string& f) const { return chk::Checker({mdp}, false).check(dir / f); }
};

// Rule 8b's bound: min(2^-20 ||r|| / (1 - gamma), 2^-36 ||r|| / (1 - gamma)^2).
mpq_class contract(const mpq_class& r_norm, const mpq_class& gamma) {
  mpq_class a = r_norm / (1 - gamma), b = a / (1 - gamma);
  mpq_div_2exp(a.get_mpq_t(), a.get_mpq_t(), chk::kQStarContractBits);
  mpq_div_2exp(b.get_mpq_t(), b.get_mpq_t(), chk::kQStarContractSquaredBits);
  return std::min(a, b);
}

mpq_class Q(const Json& j) {
  mpq_class q(j.get<std::string>());
  q.canonicalize();
  return q;
}
Json iv(const mpq_class& lo, const mpq_class& hi) { return Json{{"lo", lo.get_str()}, {"hi", hi.get_str()}}; }

// An exact qstar certificate turned into a true residual one of the given radius.
void widen(Json& c, const mpq_class& radius) {
  const mpq_class eps = radius * (1 - Q(c["gamma"]));
  for (auto& row : c["q"])
    for (auto& e : row) e = iv(Q(e["lo"]) - radius, Q(e["hi"]) + radius);
  c["witness"] = Json{{"kind", "residual"}, {"residual_bound", eps.get_str()}, {"radius", radius.get_str()}};
  c["lhs"] = iv(0, eps), c["rhs"] = iv(eps, eps);
}

std::string verdict(const mpq_class& l_lo, const mpq_class& l_hi, const mpq_class& r_lo, const mpq_class& r_hi) {
  return l_hi <= r_lo ? "holds" : l_lo > r_hi ? "violated" : "undecided";
}

// Delta and the steps re-derived from the Q* files (docs/certificate-spec.md, "delta"), then
// Proposition 1 and the chains from Delta, each verdict from its new enclosures. Returns the
// files whose verdict became weaker.
std::vector<std::string> rederive(const Forgery& f) {
  std::vector<std::string> weakened;
  auto distance = [&](Json& c, const std::string& a_file, const std::string& b_file) {
    const Json a = f.read(a_file), b = f.read(b_file);
    mpq_class lo = 0, hi = 0;
    std::size_t arg = 0, i = 0, A = a["q"][0].size();
    for (std::size_t s = 0; s < a["q"].size(); ++s)
      for (std::size_t k = 0; k < A; ++k, ++i) {
        const mpq_class al = Q(a["q"][s][k]["lo"]), ah = Q(a["q"][s][k]["hi"]), bl = Q(b["q"][s][k]["lo"]),
                        bh = Q(b["q"][s][k]["hi"]);
        lo = std::max({lo, mpq_class(al - bh), mpq_class(bl - ah)});
        if (const mpq_class u = std::max(mpq_class(ah - bl), mpq_class(bh - al)); u > hi) hi = u, arg = i;
      }
    c["lhs"] = iv(lo, hi), c["argmax"] = Json{arg / A, arg % A};
  };
  auto reverdict = [&](Json& c, const std::string& file) {
    const std::string v = verdict(Q(c["lhs"]["lo"]), Q(c["lhs"]["hi"]), Q(c["rhs"]["lo"]), Q(c["rhs"]["hi"]));
    if (v != c["verdict"]) weakened.push_back(file);
    c["verdict"] = v;
  };
  Json delta = f.read("delta.json");
  distance(delta, delta["lhs_from"]["source"], delta["lhs_from"]["target"]);
  delta["rhs"] = delta["lhs"], delta["exact"] = delta["lhs"]["lo"] == delta["lhs"]["hi"];
  f.write("delta.json", delta);
  for (const auto& e : fs::directory_iterator(f.dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("prop1", 0) != 0) continue;
    Json c = f.read(name);
    if (c["theorem"] == "prop1.step" && !c["same_mdp"].get<bool>()) distance(c, c["lhs_from"]["from"], c["lhs_from"]["to"]);
    if (c["theorem"] != "prop1.step") c["lhs"] = delta["lhs"];
    reverdict(c, name);
    f.write(name, c);
  }
  return weakened;
}

}  // namespace

TEST_CASE("a Q* wider than the precision contract is rejected, one at the contract is not", "[qstar-redecide]") {
  Forgery f("omega-counterexample");
  const Json honest = f.read("qstar-target.json");
  const mpq_class bound = contract(1, Q(honest["gamma"]));  // the target: one state, r = 1
  for (const auto& [radius, passes] : {std::pair{mpq_class(10), false}, {bound + mpq_class(1, 1000000) * bound, false},
                                       {bound, true}}) {
    Json c = honest;
    widen(c, radius);
    f.write("qstar-target.json", c);
    const chk::Result r = f.check("qstar-target.json");
    INFO("radius " << radius.get_str() << ": " << r.pointer << ": " << r.reason);
    CHECK(r.verified == passes);
    if (!passes) CHECK(r.reason.find("precision contract") != std::string::npos);
  }
}

// Above gamma = 1 - 2^-16 the contract's first term is the smaller: at gamma = 1 - 2^-20 and
// ||r|| = 1 it is 2^-20 * 2^20 = 1, the second 2^-36 * 2^40 = 16. So a radius of 1 passes and
// 1 + 10^-6 does not (a contract of 2^-19, or the second term alone, would let it pass).
TEST_CASE("near gamma = 1 the contract is 2^-20 ||r|| / (1 - gamma)", "[qstar-redecide]") {
  std::string tmpl = (fs::temp_directory_path() / "ttql-contract-XXXXXX").string();
  REQUIRE(mkdtemp(tmpl.data()) != nullptr);
  const fs::path root = tmpl, pair = root / "near-one.json", dir = root / "out";
  std::ofstream(pair) << R"({"source": {"gamma": "1048575/1048576", "reward": [[1]], "transition": [[[1]]]},
                            "target": {"gamma": "1048575/1048576", "reward": [["1/2"]], "transition": [[[1]]]}})";
  REQUIRE(std::system((std::string(TTQL_CERTIFY_BINARY) + " '" + pair.string() + "' --out '" + dir.string() +
                       "' --no-rates -q > /dev/null").c_str()) == 0);
  const auto read = [&] {
    std::ifstream in(dir / "qstar-source.json");
    return Json::parse(in);
  };
  const Json honest = read();
  REQUIRE(Q(honest["q"][0][0]["lo"]) == 1048576);  // Q* = 1 / (1 - gamma), exactly
  REQUIRE(contract(1, Q(honest["gamma"])) == 1);
  for (const auto& [radius, passes] : {std::pair{mpq_class(1000001, 1000000), false}, {mpq_class(1), true}}) {
    Json c = honest;
    widen(c, radius);
    std::ofstream(dir / "qstar-source.json") << c.dump(1) << "\n";
    const chk::Result r = chk::Checker({pair.string()}, false).check(dir / "qstar-source.json");
    INFO("radius " << radius.get_str() << ": " << r.pointer << ": " << r.reason);
    CHECK(r.verified == passes);
    if (!passes) CHECK(r.reason.find("precision contract") != std::string::npos);
  }
  fs::remove_all(root);
}

TEST_CASE("a widened Q* cannot turn a decided Proposition 1 instance undecided", "[qstar-redecide]") {
  for (const std::string name : {"omega-counterexample", "hand-pair"}) {
    Forgery f(name);
    Json target = f.read("qstar-target.json");
    // Within the contract (so rule 8b passes), and enough to cover the pair's ties.
    widen(target, contract(mpq_class(9, 10), Q(target["gamma"])) / 4);  // both targets' ||r|| is at least 9/10
    f.write("qstar-target.json", target);
    const std::vector<std::string> weakened = rederive(f);
    INFO(name);
    REQUIRE(!weakened.empty());
    for (const auto& file : weakened) {
      const chk::Result r = f.check(file);
      INFO(file << ": " << r.pointer << ": " << r.reason);
      CHECK_FALSE(r.verified);
      CHECK(r.reason.find("weaker than the checker's") != std::string::npos);
    }
    // Control: the re-derived certificates whose verdict did not move all verify.
    for (const auto& e : fs::directory_iterator(f.dir)) {
      const std::string file = e.path().filename().string();
      if ((file.rfind("prop1", 0) == 0 || file.rfind("qstar", 0) == 0 || file == "delta.json") &&
          std::find(weakened.begin(), weakened.end(), file) == weakened.end()) {
        const chk::Result r = f.check(file);
        INFO(file << ": " << r.pointer << ": " << r.reason);
        CHECK(r.verified);
      }
    }
  }
}

TEST_CASE("the checker's exact Q* equals the hand-solved one from any starting policy", "[qstar-redecide]") {
  std::ifstream in(kSource + "/examples/hand-pair.json");
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const chk::PairFile pair = chk::load_pair(bytes, "hand-pair.json", false);
  // Source: gamma 1/2; Q*(0,0) = 1 + V(0)/2, Q*(0,1) = V(1)/2, Q*(1,0) = V(1)/2,
  // Q*(1,1) = 1/2 + (V(0) + V(1))/4: V = (2, 4/3), so Q* = [[2, 2/3], [2/3, 4/3]].
  const std::vector<mpq_class> expected = {2, mpq_class(2, 3), mpq_class(2, 3), mpq_class(4, 3)};
  for (const std::vector<std::size_t>& start : {std::vector<std::size_t>{0, 0}, {0, 1}, {1, 0}, {1, 1}}) {
    const auto q = chk::exact_qstar({pair.source, pair.source.r, pair.source.gamma, pair.source.r_norm}, start);
    REQUIRE(q);
    CHECK(*q == expected);
  }
}
