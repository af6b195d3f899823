// Issue 26, the rates part: a rates row's verdict is the checker's own at each of its n, or
// "undecided" only within the certificate's resolution (docs/certificate-spec.md, "Verdicts");
// a range row starts above 8; the checker's intervals built from rationals enclose them. Each
// case fails on one mutation of the checker (docs/testing.md, "Checker mutations").
//
// tests/rates-fixtures/ holds two producer outputs, written by
//   ttql-certify rates --gamma-beta 1e-30 --n 1..10 --precision 256   (thm3-middle-c1_10...0.json)
//   ttql-certify rates --gamma-beta 9/10 --n 1..8,32768..39999        (thm3-final-c9_10.json)
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "checker.hpp"
#include "rates_interval.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

const std::string kSource = TTQL_SOURCE_DIR, kHandPair = kSource + "/examples/hand-pair.json";
const std::string kMiddle = "thm3-middle-c3_5.json", kTiny = "thm3-middle-c1_1000000000000000000000000000000.json";

// A fresh copy of a directory of the source tree, whose one file is replaced and checked alone.
struct Work {
  test::TempDir tmp{"redecide"};
  fs::path source, dir = tmp / "d";
  explicit Work(const std::string& from) : source(kSource + "/" + from) { fs::copy(source, dir); }
  Json load(const std::string& file) const { return Json::parse(test::slurp(source / file)); }  // the original
  chk::Result check(const std::string& file, const Json& doc, const std::vector<std::string>& mdp = {kHandPair}) const {
    test::write_file(dir / file, doc.dump(1) + "\n");
    return chk::Checker(mdp, false).check(dir / file);
  }
};

void require_rejected(const chk::Result& r, const std::string& pointer, const std::string& words) {
  INFO(r.pointer << ": " << r.reason);
  REQUIRE_FALSE(r.verified);
  CHECK(r.pointer == pointer);
  CHECK_THAT(r.reason, Catch::Contains(words));
}

Json interval(const mpq_class& lo, const mpq_class& hi) { return Json{{"lo", lo.get_str()}, {"hi", hi.get_str()}}; }
mpq_class q(const Json& x) {
  mpq_class v(x.get<std::string>());
  return v.canonicalize(), v;
}

}  // namespace

// Mutation: a claimed "undecided" accepted without re-deciding (single rows).
TEST_CASE("rates: Theorem 3's violations at n = 1, 2 widened and called undecided are rejected", "[rates-redecide]") {
  const Work w("certs/hand-pair");
  for (int i : {0, 1}) {
    Json doc = w.load(kMiddle);
    doc["rows"][i]["rhs"] = interval(0, 1), doc["rows"][i]["verdict"] = "undecided";  // still true, and consistent
    require_rejected(w.check(kMiddle, doc), "/rows/" + std::to_string(i) + "/verdict",
                     "weaker than the checker's: at n = " + std::to_string(i + 1) + " its enclosures give 'violated'");
  }
}

// Mutations: the range rule (n <= 8) skipped; a range row's verdict not re-decided at each n.
TEST_CASE("rates: rows merged into one undecided range row are rejected", "[rates-redecide]") {
  const Work w("certs/hand-pair");
  Json doc = w.load(kMiddle);
  Json rows = Json::array({{{"n_from", 1}, {"n_to", 100}, {"lhs", interval(0, 2)}, {"rhs", interval(0, 2)}, {"verdict", "undecided"}}});
  for (const Json& r : doc["rows"])
    if (r.value("n", 0) > 100) rows.push_back(r);
  doc["rows"] = rows;
  require_rejected(w.check(kMiddle, doc), "/rows/0/n_from", "a row of its own for each n <= 8");

  for (const char* verdict : {"undecided", "violated"}) {
    doc = w.load(kMiddle);
    REQUIRE(doc["rows"][8]["n_from"] == 9);
    doc["rows"][8]["verdict"] = verdict;
    require_rejected(w.check(kMiddle, doc), "/rows/8/verdict",
                     verdict == std::string("undecided") ? "weaker than the checker's: at n = 9 its enclosures give 'holds'"
                                                         : "at n = 9 the checker's enclosures give 'holds'");
  }
}

// Mutation: a block of a range row claimed "undecided" accepted without showing its n within
// the resolution (the blocks of 2 n from n = 32768 at c = 9/10).
TEST_CASE("rates: an undecided range row checked by blocks is rejected at its first n", "[rates-redecide]") {
  const Work w("tests/rates-fixtures");
  Json doc = w.load("thm3-final-c9_10.json");
  REQUIRE(doc["rows"][8]["n_from"] == 32768);
  doc["rows"][8]["verdict"] = "undecided";
  require_rejected(w.check("thm3-final-c9_10.json", doc, {}), "/rows/8/verdict",
                   "weaker than the checker's: at n = 32768 its enclosures give 'holds'");
}

// Mutation: the range rule (n <= 8) skipped. n = 5..100 all hold, and the merged row's
// enclosures are the hull of the rows it replaces: only the rule rejects it.
TEST_CASE("rates: a range row starting at n <= 8 is rejected, its verdicts agreeing", "[rates-redecide]") {
  const Work w("certs/hand-pair");
  Json doc = w.load(kMiddle), rows = Json::array(), merged;
  for (const Json& r : doc["rows"]) {
    const std::uint64_t first = r.contains("n") ? r["n"].get<std::uint64_t>() : r["n_from"].get<std::uint64_t>();
    if (first < 5 || first > 100) {
      rows.push_back(r);
      continue;
    }
    REQUIRE(r["verdict"] == "holds");
    if (merged.is_null()) merged = {{"n_from", 5}, {"n_to", 100}, {"lhs", r["lhs"]}, {"rhs", r["rhs"]}, {"verdict", "holds"}};
    for (const char* side : {"lhs", "rhs"})
      merged[side] = interval(std::min(q(merged[side]["lo"]), q(r[side]["lo"])), std::max(q(merged[side]["hi"]), q(r[side]["hi"])));
    if (first == 9) rows.push_back(merged);
  }
  doc["rows"] = rows;
  REQUIRE(doc["rows"].size() == 9);
  require_rejected(w.check(kMiddle, doc), "/rows/4/n_from", "a row of its own for each n <= 8");
}

// Mutation: rule 13's containment (inside) skipped. The moved enclosures keep every verdict.
TEST_CASE("rates: an enclosure that misses the checker's value is rejected", "[rates-redecide]") {
  const Work w("certs/hand-pair");
  Json doc = w.load(kMiddle);
  Json& rhs = doc["rows"][2]["rhs"];  // n = 3: holds, and still holds above its value
  const mpq_class lo = q(rhs["lo"]), hi = q(rhs["hi"]);
  rhs = interval(2 * hi - lo, 3 * hi - 2 * lo);
  require_rejected(w.check(kMiddle, doc), "/rows/2/rhs", "does not contain the checker's enclosure");

  doc = w.load(kMiddle);
  Json& lhs = doc["rows"][8]["lhs"];  // the range 9..100: its lhs hull cut at its middle
  lhs["hi"] = mpq_class((q(lhs["lo"]) + q(lhs["hi"])) / 2).get_str();
  require_rejected(w.check(kMiddle, doc), "/rows/8/lhs", "does not contain the checker's enclosure");
}

// Mutation: a claimed "undecided" accepted without re-deciding (lemma2 rows).
TEST_CASE("rates: a decidable Lemma 2 row widened and called undecided is rejected", "[rates-redecide]") {
  const Work w("tests/reject/base-rates");
  const std::string file = "lemma2-hypothesis+conclusion.json";
  Json doc = w.load(file);
  REQUIRE(doc["rows"][3]["b"] == 10);
  doc["rows"][3]["rhs"] = interval(0, 3), doc["rows"][3]["verdict"] = "undecided";
  require_rejected(w.check(file, doc, {}), "/rows/3/verdict",
                   "weaker than the checker's: at (a, b) = (2, 10) its enclosures give 'holds'");
}

// Mutation: the interval's lower end rounded up (or the upper down) when built from a rational.
TEST_CASE("rates: the checker's interval from a rational encloses it exactly", "[rates-redecide]") {
  gmp_randclass random(gmp_randinit_default);
  random.seed(26);
  for (const mpfr_prec_t p : {85, 160, 1056}) {
    const mpz_class one_ulp = mpz_class(1) << static_cast<unsigned long>(p);
    std::vector<mpq_class> xs;
    auto add = [&](mpq_class x) { x.canonicalize(), xs.push_back(x), xs.push_back(-x); };
    for (const mpq_class& x : std::vector<mpq_class>{mpq_class(1, 3), 0, 7, mpq_class(2, 3) / one_ulp}) add(x);
    for (int k = 0; k < 50; ++k) {  // m: p bits, so m and m + 1 are representable, m + 1/2 is not
      const mpz_class m = random.get_z_bits(static_cast<unsigned long>(p)) | (mpz_class(1) << static_cast<unsigned long>(p - 1));
      const mpq_class tiny = mpq_class(1, 3) / one_ulp, half(mpz_class(2 * m + 1), mpz_class(2));
      for (const mpq_class& x : std::vector<mpq_class>{m + tiny, m - tiny, half, half + tiny, half - tiny}) add(x);  // near-ties
      add(mpq_class(mpz_class(random.get_z_bits(300) + 1), mpz_class(random.get_z_bits(200) + 1)));
    }
    for (const mpq_class& x : xs) {
      const chk::Iv iv(x, p);
      INFO("p = " << p << ", x = " << x.get_str());
      REQUIRE(mpfr_cmp_q(iv.lo, x.get_mpq_t()) <= 0);
      REQUIRE(mpfr_cmp_q(iv.hi, x.get_mpq_t()) >= 0);
    }
  }
}

// Mutation: the resolution at the certificate's full precision, not capped at the 80-bit
// endpoints: at 256 bits the written rows n = 2..8 overlap though the sides differ (by ~c).
TEST_CASE("rates: honest certificates verify, rows that only the 80-bit endpoints leave undecided too", "[rates-redecide]") {
  const Work w("tests/rates-fixtures");
  for (const std::string& file : {kTiny, std::string("thm3-final-c9_10.json")}) {
    const chk::Result r = chk::Checker({}, false).check(w.dir / file);
    INFO(file << ": " << r.pointer << ": " << r.reason);
    CHECK(r.verified);
  }
  REQUIRE(w.load(kTiny)["rows"][1]["verdict"] == "undecided");
  for (const std::string name : {"hand-pair", "omega-counterexample"})
    for (const auto& [file, r] : chk::Checker({kSource + "/examples/" + name + ".json"}, false).check_directory(kSource + "/certs/" + name)) {
      INFO(file << ": " << r.pointer << ": " << r.reason);
      CHECK(r.verified);
    }
}
