// The checker's streamed reader: its number reader against an oracle, the compact
// rationals (inline and fallback compare equal), and every input rule of a pair file and of a
// qstar certificate's streamed arrays giving the pointer and reason of the tree reader.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <regex>
#include <stdlib.h>

#include "checker.hpp"
#include "limits.hpp"

namespace fs = std::filesystem;

namespace {

mpq_class Q(const char* text) { return mpq_class(text); }

// A pair file's Failure: pointer and reason; ("", "") if it loads.
std::pair<std::string, std::string> pair_failure(const std::string& text, bool normalize = false) {
  try {
    chk::load_pair(text, "t.json", normalize);
    return {"", ""};
  } catch (const chk::Failure& f) {
    CHECK(f.code == 2);
    return {f.pointer, f.reason};
  }
}

const std::string kHand =  // docs/input-format.md's worked pair, in a line
    R"({"format": "ttql-mdp-pair/1", "name": "hand-pair", "source": {"gamma": "1/2", "reward": [[1, 0], [0, 0.5]],)"
    R"( "transition": [[[1, 0], {"1": 1}], [{"1": 1}, [0.5, 0.5]]]}, "target": {"gamma": 0.6,)"
    R"( "reward": [[0.9, 0], [0, 0.5]], "transition": [[[1, 0], {"1": 1}], [{"1": 1}, {"0": 0.6, "1": 0.4}]]}})";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

// The input-number grammar (docs/input-format.md, "Numbers") by a regular expression, valued
// with GMP from the matched parts: an oracle written apart from the checker's reader.
std::optional<mpq_class> reference_number(const std::string& t) {
  static const std::regex grammar(R"(([+-]?)([0-9]+)(?:/([0-9]+)|(?:\.([0-9]+))?(?:[eE]([+-]?)([0-9]+))?))");
  std::smatch m;
  if (!std::regex_match(t, m, grammar)) return std::nullopt;
  mpz_class num(m[2].str() + m[4].str(), 10), den(m[3].matched ? m[3].str() : "1", 10), ten = 10, scale;
  if (den == 0) return std::nullopt;
  long e = -static_cast<long>(m[4].length());
  if (m[6].matched) {
    const mpz_class x(m[6].str(), 10);
    if (x > 10000) return std::nullopt;
    e += (m[5].str() == "-" ? -1 : 1) * x.get_si();
  }
  mpz_pow_ui(scale.get_mpz_t(), ten.get_mpz_t(), static_cast<unsigned long>(e < 0 ? -e : e));
  (e < 0 ? den : num) *= scale;
  mpq_class q(m[1].str() == "-" ? mpz_class(-num) : num, den);
  q.canonicalize();
  return q;
}

TEST_CASE("the one number reader (64-bit path or GMP) answers as an independent oracle", "[reader]") {
  for (const char* t : {"0.10", "1/10", "-0", "+0.5", "-6/4", "1E2", "1e-19", "1e-20", "9223372036854775807",
                        "9223372036854775808", "18446744073709551616", "0.0000000000000000001", "1e40", "1e41",
                        "00012.50", "12345678901234567890123", "5e+3", "7/0", "1.", ".5", "1e", "0x10", "", "-",
                        "1/-2", "1 ", "NaN", "1e10000", "1e10001", "1e000010000", "0e-10000", "-9223372036854775808",
                        "99999999999999999999/3", "0000000000000000000000001/2", "53802001605e14", "9e18",
                        "9223372036854775807e0", "92233720368547758070e-1", "-1.5e-19", "25/10e1"}) {
    const auto exact = reference_number(t);
    chk::Rationals r;
    CHECK(r.push_number(t) == exact.has_value());
    if (exact) CHECK(r[0] == *exact);
    CHECK(chk::parse_number(t) == exact);
  }
  chk::Rationals r;
  r.push_number("9223372036854775807"), r.push_number("9223372036854775808");
  CHECK(r.small(0));   // INT64_MAX is inline
  CHECK(!r.small(1));  // one more is not
  std::mt19937_64 rng(7);
  const std::string alphabet = "0123456789000.-+/eE";
  for (int trial = 0; trial < 200000; ++trial) {  // random texts: both agree on acceptance and value
    std::string t;
    for (std::size_t n = 1 + rng() % 24; n > 0; --n) t += alphabet[rng() % alphabet.size()];
    const auto exact = reference_number(t);
    chk::Rationals one;
    REQUIRE(one.push_number(t) == exact.has_value());
    if (exact) REQUIRE(one[0] == *exact);
  }
}

TEST_CASE("an inline rational and a fallback one of the same value compare equal", "[reader]") {
  chk::Rationals a, b;
  // 2^64 / 2: the text overflows 64 bits, its value does not
  for (const char* t : {"1/10", "0.5", "36893488147419103232/4", "18446744073709551616", "-0", "1e19"}) a.push_number(t);
  for (const char* t : {"0.10", "184467440737095516160/368934881474191032320", "9223372036854775808",
                        "1.8446744073709551616e19", "0", "10000000000000000000"})
    b.push_number(t);
  CHECK(a == b);
  for (std::size_t i = 0; i < a.size(); ++i) {
    chk::RationalView v;
    a.view(i, v);
    const mpq_class q = a[i];
    CHECK(mpz_cmp(v.num, q.get_num_mpz_t()) == 0);
    CHECK(mpz_cmp(v.den, q.get_den_mpz_t()) == 0);
    CHECK(a.digits(i) == mpz_sizeinbase(q.get_num_mpz_t(), 10) + mpz_sizeinbase(q.get_den_mpz_t(), 10));
    CHECK(a.sign(i) == sgn(q));
  }
  b.truncate(2), b.push_number("7");
  CHECK(b.size() == 3);
  CHECK(b[2] == 7);
  CHECK(!(a == b));
}

TEST_CASE("the streamed pair reader gives the worked pair's exact MDPs and distances", "[reader]") {
  const chk::PairFile p = chk::load_pair(kHand, "t.json", false);
  REQUIRE(p.source.S == 2);
  REQUIRE(p.source.A == 2);
  CHECK(p.source.gamma == Q("1/2"));
  CHECK(p.target.gamma == Q("3/5"));
  CHECK(p.source.row(0) == std::vector<std::pair<std::size_t, mpq_class>>{{0, 1}});  // the dense zero is dropped
  CHECK(p.source.row(3) == std::vector<std::pair<std::size_t, mpq_class>>{{0, Q("1/2")}, {1, Q("1/2")}});
  CHECK(p.target.row(3) == std::vector<std::pair<std::size_t, mpq_class>>{{0, Q("3/5")}, {1, Q("2/5")}});
  CHECK(p.target.r[0] == Q("9/10"));
  CHECK(!p.same_P);
  CHECK(!p.same_r);
  CHECK(p.reward_distance == Q("1/10"));
  CHECK(p.induced_distance == Q("1/5"));
  CHECK(p.entrywise_distance == Q("1/10"));
  // The same values written otherwise (a sparse row in another key order, fractions, a
  // numerator beyond 64 bits, an exponent) are the same MDP.
  std::string same = replaced(kHand, R"({"0": 0.6, "1": 0.4})", R"({"1": "4e-1", "0": "30000000000000000000000/50000000000000000000000"})");
  same = replaced(same, R"("reward": [[0.9, 0])", R"("reward": [["0.90", -0])");
  const chk::PairFile q = chk::load_pair(same, "t.json", false);
  CHECK(q.target.same_transitions(p.target));
  CHECK(q.target.r == p.target.r);
  const std::string twin = replaced(replaced(kHand, R"({"0": 0.6, "1": 0.4})", R"([0.5, "1/2"])"), R"("gamma": 0.6)",
                                    R"("gamma": "5e-1")");
  const chk::PairFile t = chk::load_pair(replaced(twin, R"([[0.9, 0], [0, 0.5]])", R"([["1", "0/3"], ["-0", "0.50"]])"),
                                         "t.json", false);
  CHECK(t.same_P);
  CHECK(t.same_r);
  CHECK(t.same_gamma);
  CHECK(t.induced_distance == 0);
  CHECK(chk::load_pair(replaced(kHand, "[0.5, 0.5]", "[1, 3]"), "t.json", true).source.row(3) ==
        std::vector<std::pair<std::size_t, mpq_class>>{{0, Q("1/4")}, {1, Q("3/4")}});  // normalized
}

TEST_CASE("a pair file may start with a whole UTF-8 byte-order mark, as for the producer", "[reader]") {
  const chk::PairFile p = chk::load_pair("\xef\xbb\xbf" + kHand, "t.json", false);
  CHECK(p.target.same_transitions(chk::load_pair(kHand, "t.json", false).target));
  CHECK(p.sha256 == chk::sha256_hex("\xef\xbb\xbf" + kHand));  // the hash is of the file's bytes, mark included
  const std::pair<std::string, std::string> partial{"(MDP file)", "invalid byte-order mark; must be EF BB BF if given"};
  CHECK(pair_failure("\xef\xbb" + kHand) == partial);
  CHECK(pair_failure("\xef" + kHand) == partial);
  CHECK(pair_failure("\xef\xbb\xbf\xef\xbb\xbf" + kHand).second.find("not valid JSON") == 0);  // one mark only
}

TEST_CASE("every input rule of a pair file keeps its pointer and reason when streamed", "[reader]") {
  using P = std::pair<std::string, std::string>;
  const std::string src = "(MDP file)/source";
  CHECK(pair_failure(kHand) == P{"", ""});
  CHECK(pair_failure(replaced(kHand, R"([{"1": 1}, [0.5)", R"([{"1": 1, "1": 1}, [0.5)")) ==
        P{src + "/transition/1/0/1", "duplicate key"});
  CHECK(pair_failure(replaced(kHand, "[[1, 0], {", "[[" + std::string(70, '[') + std::string(70, ']') + ", 0], {")).second ==
        "nested deeper than 64");
  CHECK(pair_failure(replaced(kHand, "0.6,", std::string("0.6\0,", 5))).second.find("a NUL byte at byte") !=
        std::string::npos);
  CHECK(pair_failure(kHand + " 1").first == "(MDP file)");
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", "[0.5, 0.5.]")).second.find("'0.5.' is not a number") !=
        std::string::npos);
  // a bad number is reported before an earlier structural error, as the tree reader did
  CHECK(pair_failure(replaced(replaced(kHand, R"("name")", R"(,"name")"), "[0.5, 0.5]", "[0.5, 1.]")).second.find(
            "'1.' is not a number") != std::string::npos);
  CHECK(pair_failure(replaced(kHand, R"([{"1": 1}, [0.5)", R"([{"01": 1}, [0.5)")) ==
        P{src + "/transition/1/0/01", "expected an integer in [0, 2)"});
  CHECK(pair_failure(replaced(kHand, R"([{"1": 1}, [0.5)", R"([{"2": 1}, [0.5)")) ==
        P{src + "/transition/1/0/2", "expected an integer in [0, 2)"});
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", "[0.5, 0.5, 0]")) == P{src + "/transition/1/1", "expected 2 entries, found 3"});
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", "[1.5, -0.5]")) == P{src + "/transition/1/1/1", "negative probability"});
  CHECK(pair_failure(replaced(kHand, R"({"0": 0.6, "1": 0.4})", R"({"1": -0.4, "0": 1.4})")) ==
        P{"(MDP file)/target/transition/1/1/1", "negative probability"});
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", "[0.5, 0.6]")) == P{src + "/transition/1/1", "row does not sum to 1"});
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", "[0, 0]"), true) == P{src + "/transition/1/1", "row does not sum to 1"});
  // A longer reward row makes A = 3 (a ragged pair): state 1's two transition rows are then too few.
  CHECK(pair_failure(replaced(kHand, "[[1, 0], [0, 0.5]]", "[[1, 0], [0, 0.5, 1]]")) == P{src + "/transition/1", "expected 3 entries, found 2"});
  CHECK(pair_failure(replaced(kHand, "[[1, 0], [0, 0.5]]", "[[1, 0], []]")) == P{src + "/reward/1", "a state needs at least one choice (give it a self-loop)"});
  CHECK(pair_failure(replaced(kHand, "[[0.9, 0], [0, 0.5]]", "[[0.9, 0], [0]]")) ==
        P{"(MDP file)/target/reward/1", "expected 2 rewards, as the source's state 1 has (a pair shares its choice sets)"});
  CHECK(pair_failure(replaced(kHand, "[[1, 0], [0, 0.5]]", R"([[1, "x"], [0, 0.5]])")) == P{src + "/reward/0/1", "not an exact rational"});
  CHECK(pair_failure(replaced(kHand, "[[1, 0], [0, 0.5]]", "[[1, true], [0, 0.5]]")) == P{src + "/reward/0/1", "expected a number"});
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", R"([0.5, "1/0"])")) == P{src + "/transition/1/1/1", "not an exact rational"});
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", "0.5")) == P{src + "/transition/1/1", "a row must be an array or an object"});
  CHECK(pair_failure(replaced(kHand, R"([[[1, 0], {"1": 1}], [{"1": 1}, {"0")", R"([[[1, 0], {"1": 1}]], "x": [[{"1": 1}, {"0")")) ==
        P{"(MDP file)/target/x", "unknown field"});
  CHECK(pair_failure(replaced(kHand, R"([[[1, 0], {"1": 1}], [{"1": 1}, {"0")", R"([[[1, 0], {"1": 1}, {"0")")) ==
        P{"(MDP file)/target/transition", "expected 2 entries, found 1"});
  CHECK(pair_failure(replaced(kHand, "[[1, 0], [0, 0.5]]", "[[], [0, 0.5]]")) ==
        P{src + "/reward", "expected a non-empty array of non-empty arrays"});
  // The first error in document order of the checks: state 0's (set aside as a tree, for its
  // key "01") before state 1's (streamed), and the source's before the target's.
  CHECK(pair_failure(replaced(replaced(kHand, R"({"1": 1}], [{"1": 1}, [0.5)", R"({"01": 1}], [{"1": 1}, [0.5)"),
                              "[0.5, 0.5]", "[0.5]")) == P{src + "/transition/0/1/01", "expected an integer in [0, 2)"});
  CHECK(pair_failure(replaced(replaced(kHand, "[0.5, 0.5]", "[0.5]"), "[[1, 0], [0, 0.5]]", R"([[1, 0], [0, "y"]])")) ==
        P{src + "/reward/1/1", "not an exact rational"});
  // Row sums: by 64-bit words where the common denominator fits, else in GMP, alike.
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", R"(["1/4294967311", "1/4294967357"])")) ==
        P{src + "/transition/1/1", "row does not sum to 1"});  // lcm beyond 2^64
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", R"(["1/18446744073709551629", "18446744073709551628/18446744073709551629"])")) ==
        P{"", ""});  // denominators beyond 64 bits
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", R"(["9223372036854775807/9223372036854775808", "1/9223372036854775808"])")) ==
        P{"", ""});
  CHECK(pair_failure(replaced(kHand, "[0.5, 0.5]", R"(["9223372036854775807/9223372036854775808", "2/9223372036854775808"])")) ==
        P{src + "/transition/1/1", "row does not sum to 1"});
  // A JSON number beyond double range is read exactly, like its text in a string.
  const chk::PairFile big = chk::load_pair(replaced(kHand, "[[0.9, 0]", "[[1e400, 0]"), "t.json", false);
  CHECK(big.target.r[0] == mpq_class(mpz_class("1" + std::string(400, '0'))));
}

TEST_CASE("the pair's digit limit counts every number in document order", "[reader]") {
  // gamma 1/2, every 0 (0/1), 1 and 1/2 count 2 digits each: the 11th number passes 21
  const std::size_t saved = chk::input_limits.pair_digits;
  chk::input_limits.pair_digits = 21;
  const auto f = pair_failure(kHand);
  chk::input_limits.pair_digits = 22;
  const auto g = pair_failure(kHand);
  chk::input_limits.pair_digits = saved;
  CHECK(f.first == "(MDP file)/source/transition/1/1/1");
  CHECK(f.second.find("limit: the pair's numbers have at most 21 digits") == 0);
  CHECK(g.first == "(MDP file)/target/gamma");  // 3/5: the target's first digits pass 22
}

TEST_CASE("a qstar certificate's streamed /q and /policy keep every rule's pointer and reason", "[reader]") {
  std::string tmpl = (fs::temp_directory_path() / "ttql-reader-XXXXXX").string();
  REQUIRE(mkdtemp(tmpl.data()) != nullptr);
  const fs::path dir = fs::path(tmpl) / "hand-pair";
  fs::copy(std::string(TTQL_SOURCE_DIR) + "/certs/hand-pair", dir);
  const fs::path file = dir / "qstar-source.json";
  std::string original;
  {
    std::ifstream in(file, std::ios::binary);
    original.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto q_at = original.find("\"q\": ["), policy_at = original.find("\"policy\": [");
  REQUIRE(q_at != std::string::npos);
  REQUIRE(policy_at != std::string::npos);
  auto result = [&](const std::string& text) {  // a fresh checker each time: no cached verdict
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    chk::Checker checker({std::string(TTQL_SOURCE_DIR) + "/examples/hand-pair.json"}, false);
    const chk::Result r = checker.check(file);
    return std::pair<std::string, std::string>{r.pointer, r.reason};
  };
  auto with = [&](std::size_t at, const std::string& key, const std::string& value) {  // key's array replaced
    const std::size_t start = at + key.size() + 2, end = original.find("\n ]", start) + 3;
    return original.substr(0, start) + value + original.substr(end);
  };
  using P = std::pair<std::string, std::string>;
  CHECK(result(original) == P{"", ""});
  // the hand pair's source: Q* = [[2, 2/3], [2/3, 4/3]], exact
  const std::string q = R"([[{"lo": "2", "hi": "2"}, {"lo": "2/3", "hi": "2/3"}], [{"lo": "2/3", "hi": "2/3"}, {"lo": "4/3", "hi": "4/3"}]])";
  REQUIRE(result(with(q_at, "\"q\"", q)) == P{"", ""});
  CHECK(result(with(q_at, "\"q\"", replaced(q, R"("lo": "4/3")", R"("lo": "04/3")"))) ==
        P{"/q/1/1/lo", "'04/3' is not a canonical rational P or P/Q"});
  CHECK(result(with(q_at, "\"q\"", replaced(q, R"("lo": "4/3")", R"("lo": "8/6")"))) == P{"/q/1/1/lo", "rational not in lowest terms"});
  CHECK(result(with(q_at, "\"q\"", replaced(q, R"("lo": "4/3")", R"("lo": "5/3")"))) == P{"/q/1/1", "lo > hi"});
  CHECK(result(with(q_at, "\"q\"", replaced(q, R"("lo": "4/3")", R"("x": 1, "lo": "4/3")"))) == P{"/q/1/1/x", "unknown field"});
  CHECK(result(with(q_at, "\"q\"", replaced(q, R"(, {"lo": "4/3", "hi": "4/3"})", ""))) == P{"/q/1", "expected 2 entries, found 1"});
  CHECK(result(with(q_at, "\"q\"", replaced(q, "]]", "], []]"))) == P{"/q", "expected 2 entries, found 3"});
  CHECK(result(with(q_at, "\"q\"", R"({"0": 1})")) == P{"/q", "expected an array, found an object"});
  CHECK(result(with(q_at, "\"q\"", replaced(q, R"([{"lo": "2/3", "hi": "2/3"}, {"lo": "4/3", "hi": "4/3"}])", "7"))) ==
        P{"/q/1", "expected an array, found a number"});
  // rational()'s text rules on an endpoint, whether the 64-bit path or rational() itself reads it
  const std::pair<const char*, const char*> endpoints[] = {
      {"-0", "'-0' is not a canonical rational P or P/Q"}, {"+1", "'+1' is not a canonical rational P or P/Q"},
      {"0/5", "rational not in lowest terms"},            {"-2/4", "rational not in lowest terms"},
      {"0/1", "denominator must exceed 1"},               {"1/1", "denominator must exceed 1"},
      {"4/0", "denominator must exceed 1"},               {"1/-3", "'1/-3' is not a canonical rational P or P/Q"},
      {"13/9", "lo > hi"},                                 {"12345678901234567891/3", "lo > hi"}};
  for (const auto& [text, reason] : endpoints) {
    const std::string edited = replaced(q, R"("lo": "4/3")", std::string(R"("lo": ")") + text + "\"");
    CHECK(result(with(q_at, "\"q\"", edited)) == P{reason == std::string("lo > hi") ? "/q/1/1" : "/q/1/1/lo", reason});
  }
  // valid endpoints in (0, 4/3), the policy still greedy: inline, by rational() (19 digits) and
  // held inline, and beyond 64 bits: then the exact witness fails there
  for (const char* text : {"1/2", "1234567890123456789/1234567890123456790", "9223372036854775807/9223372036854775808",
                           "92233720368547758071/92233720368547758080"}) {
    CHECK(result(with(q_at, "\"q\"", replaced(q, R"("lo": "4/3")", std::string(R"("lo": ")") + text + "\""))) ==
          P{"/q/1/1", "an exact witness has lo = hi"});
  }
  // a row set aside (row 0: "02") is reported before a streamed row's error (row 1's count)
  CHECK(result(with(q_at, "\"q\"", replaced(replaced(q, R"({"lo": "2", "hi": "2"})", R"({"lo": "02", "hi": "2"})"),
                                            R"(, {"lo": "4/3", "hi": "4/3"})", ""))) ==
        P{"/q/0/0/lo", "'02' is not a canonical rational P or P/Q"});
  CHECK(result(with(q_at, "\"q\"", replaced(q, R"("lo": "2/3", "hi": "2/3"}], [)", R"("lo": "1/2", "hi": "2/3"}], [)"))).first ==
        "/q/0/1");  // exact witness: lo = hi
  CHECK(result(with(policy_at, "\"policy\"", "[\"0\", 0]")) == P{"/policy/0", "expected a number, found a string"});
  CHECK(result(with(policy_at, "\"policy\"", "[5, 0]")) == P{"/policy/0", "expected an integer in [0, 2)"});
  CHECK(result(with(policy_at, "\"policy\"", "[0, 1.0]")) == P{"/policy/1", "expected an integer in [0, 2)"});
  CHECK(result(with(policy_at, "\"policy\"", "[0, 5000000000]")) == P{"/policy/1", "expected an integer in [0, 2)"});
  CHECK(result(with(policy_at, "\"policy\"", "[0, 0, 0]")) == P{"/policy", "expected 2 entries, found 3"});
  CHECK(result(with(policy_at, "\"policy\"", "[1, 1]")) == P{"/policy/0", "not the smallest greedy action"});
  fs::remove_all(tmpl);
}

TEST_CASE("the pair's text is dropped once loaded, read again for the other normalization, and must not change", "[reader]") {
  std::string tmpl = (fs::temp_directory_path() / "ttql-reader-XXXXXX").string();
  REQUIRE(mkdtemp(tmpl.data()) != nullptr);
  const fs::path dir = fs::path(tmpl) / "hand-pair", pair = fs::path(tmpl) / "hand-pair.json";
  fs::copy(std::string(TTQL_SOURCE_DIR) + "/certs/hand-pair", dir);
  fs::copy(std::string(TTQL_SOURCE_DIR) + "/examples/hand-pair.json", pair);
  auto normalized = [&](const char* name) {  // the certificate claims a normalized reading (its rows sum to 1: the same MDPs)
    std::ifstream in(dir / name, std::ios::binary);
    std::string text(std::istreambuf_iterator<char>(in), {});
    std::ofstream(dir / name, std::ios::binary | std::ios::trunc) << replaced(text, R"("normalized": false)", R"("normalized": true)");
  };
  normalized("qstar-target.json");
  {
    chk::Checker checker({pair.string()}, false);
    CHECK(checker.check(dir / "qstar-source.json").verified);
    CHECK(checker.check(dir / "qstar-target.json").verified);  // the text read again
  }
  chk::Checker checker({pair.string()}, false);
  CHECK(checker.check(dir / "qstar-source.json").verified);
  std::ofstream(pair, std::ios::app) << " ";
  const chk::Result r = checker.check(dir / "qstar-target.json");
  CHECK(r.code == 2);
  CHECK(r.reason.find("changed while the checker was reading it") != std::string::npos);
  fs::remove_all(tmpl);
}

TEST_CASE("a ragged pair is padded with copies of each short state's last choice, as the producer pads it", "[reader]") {
  // State 1 of the source has 2 choices, state 2 one; A = 3.
  const std::string ragged = R"({"source": {"gamma": "1/2", "reward": [[0, 0.25, 0.5], [1, 0], [0]],
    "transition": [[{"1": 1}, {"2": 1}, {"0": 0.5, "2": 0.5}], [{"2": 1}, {"1": 1}], [[0, 0, 1]]]},
    "target": {"gamma": "1/2", "reward": [[0, 0.25, 0.5], [0, 0.5], [0.5]],
    "transition": [[{"1": 1}, {"2": 1}, {"0": 0.25, "2": 0.75}], [{"2": 1}, {"1": 1}], [{"2": 1}]]}})";
  // The same, padded by hand: by the rule (copies of the last choice), and by another (copies of choice 0).
  const std::string last = R"({"source": {"gamma": "1/2", "reward": [[0, 0.25, 0.5], [1, 0, 0], [0, 0, 0]],
    "transition": [[{"1": 1}, {"2": 1}, {"0": 0.5, "2": 0.5}], [{"2": 1}, {"1": 1}, {"1": 1}], [{"2": 1}, {"2": 1}, {"2": 1}]]},
    "target": {"gamma": "1/2", "reward": [[0, 0.25, 0.5], [0, 0.5, 0.5], [0.5, 0.5, 0.5]],
    "transition": [[{"1": 1}, {"2": 1}, {"0": 0.25, "2": 0.75}], [{"2": 1}, {"1": 1}, {"1": 1}], [{"2": 1}, {"2": 1}, {"2": 1}]]}})";
  const std::string first = replaced(replaced(last, R"([1, 0, 0])", R"([1, 0, 1])"), R"([{"2": 1}, {"1": 1}, {"1": 1}], [{"2": 1}, {"2": 1}, {"2": 1}]]},)",
                                     R"([{"2": 1}, {"1": 1}, {"2": 1}], [{"2": 1}, {"2": 1}, {"2": 1}]]},)");
  const chk::PairFile p = chk::load_pair(ragged, "t.json", false), l = chk::load_pair(last, "t.json", false),
                      f = chk::load_pair(first, "t.json", false);
  REQUIRE(p.source.S == 3);
  REQUIRE(p.source.A == 3);
  CHECK(p.source.k == std::vector<std::uint32_t>{3, 2, 1});
  CHECK(p.target.k == p.source.k);
  CHECK(l.source.k.empty());
  CHECK(p.source.same_transitions(l.source));
  CHECK(p.target.same_transitions(l.target));
  CHECK(p.source.r == l.source.r);
  CHECK(p.target.r == l.target.r);
  CHECK(p.source.row(5) == std::vector<std::pair<std::size_t, mpq_class>>{{1, 1}});
  CHECK(!p.source.same_transitions(f.source));  // copies of choice 0 are another MDP
  CHECK(!(p.source.r == f.source.r));
  CHECK(p.reward_distance == 1);
  CHECK(p.induced_distance == Q("1/2"));
  CHECK(p.entrywise_distance == Q("1/4"));
}
