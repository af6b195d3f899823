// The one-pass reader (read_mdp_pair) against the DOM reader (parse_mdp_pair over
// read_json_strict) on thousands of generated documents, valid and not: the same pair, or
// the same JSON pointer and reason. Plus what only the new reader does.
#include <catch2/catch.hpp>

#include <random>
#include <sstream>

#include "ttql/core/rational.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/mdp/pair_reader.hpp"
#include "ttql/mdp/random_mdp.hpp"
#include "dom_pair_reader.hpp"

using namespace ttql;

namespace {

struct Outcome {
  bool ok = false;
  MdpPair pair;
  std::string pointer, reason;
};

Outcome run_dom(const std::string& text, const ParseOptions& o) {
  Outcome r;
  try {
    r.pair = parse_mdp_pair(read_json_strict(text), o);
    r.ok = true;
  } catch (const InputError& e) {
    r.pointer = e.pointer;
    r.reason = e.reason;
  }
  return r;
}

Outcome run_stream(const std::string& text, const ParseOptions& o) {
  Outcome r;
  try {
    r.pair = read_mdp_pair(text, o);
    r.ok = true;
  } catch (const InputError& e) {
    r.pointer = e.pointer;
    r.reason = e.reason;
  }
  return r;
}

bool canonical(const Mdp& m) {
  auto is_canonical = [](const Rational& q) {
    Integer g;
    mpz_gcd(g.backend().data(), mpq_numref(q.backend().data()), mpq_denref(q.backend().data()));
    return g == 1 && sign(denominator(q)) > 0;
  };
  if (!is_canonical(m.gamma) || m.reward.size() != m.pairs() || m.rows.size() != m.pairs()) return false;
  for (const auto& r : m.reward)
    if (!is_canonical(r)) return false;
  for (const auto& row : m.rows)
    for (std::size_t k = 0; k < row.size(); ++k)
      if (!is_canonical(row[k].probability.value()) || sign(row[k].probability) <= 0 || (k && row[k - 1].next >= row[k].next))
        return false;
  return true;
}

enum class Agreement { accepted, rejected, skipped };

// Both readers on `text`; fails the test unless they agree.
Agreement agree(const std::string& text, const ParseOptions& o) {
  const Outcome dom = run_dom(text, o), fresh = run_stream(text, o);
  INFO("document: " << text);
  INFO("DOM: " << (dom.ok ? "accepted" : dom.pointer + ": " + dom.reason));
  INFO("one pass: " << (fresh.ok ? "accepted" : fresh.pointer + ": " + fresh.reason));
  // read_json_strict refuses numbers beyond double range; the one-pass reader reads them.
  if (!dom.ok && dom.reason.find("number overflow") != std::string::npos) return Agreement::skipped;
  REQUIRE(dom.ok == fresh.ok);
  if (dom.ok) {
    CHECK(fresh.pair.name == dom.pair.name);
    CHECK(fresh.pair.normalized == dom.pair.normalized);
    CHECK(fresh.pair.normalization == dom.pair.normalization);
    CHECK(fresh.pair.source == dom.pair.source);
    CHECK(fresh.pair.target == dom.pair.target);
    CHECK(canonical(fresh.pair.source));
    CHECK(canonical(fresh.pair.target));
    return Agreement::accepted;
  }
  CHECK(fresh.pointer == dom.pointer);
  if (dom.reason.rfind("malformed JSON", 0) == 0) CHECK(fresh.reason.rfind("malformed JSON", 0) == 0);
  else CHECK(fresh.reason == dom.reason);
  return Agreement::rejected;
}

// Random documents near the format: mostly valid, each part wrong now and then.
class DocumentMaker {
 public:
  explicit DocumentMaker(std::uint64_t seed) : rng_(seed) {}

  std::string document() {
    states_ = 1 + pick(3);
    actions_ = 1 + pick(3);
    std::vector<std::string> members;
    if (chance(0.8)) members.push_back(R"("format": )" + one_of({R"("ttql-mdp-pair/1")"}, {R"("ttql-mdp-pair/2")", "1", "null"}));
    if (chance(0.7)) members.push_back(R"("name": )" + one_of({R"("t")", R"("a.b-c_d")"}, {R"("../x")", R"("")", R"("a b")", "5", R"(".x")"}));
    if (!chance(0.03)) members.push_back(R"("source": )" + mdp());
    if (!chance(0.03)) members.push_back(R"("target": )" + mdp());
    if (chance(0.03)) members.push_back(one_of({R"("sourse": 1)", R"("extra": [1, {"a": 2}])", R"("": 0)", R"("a/b~c": 0)"}, {}));
    if (chance(0.02) && !members.empty()) members.push_back(members[pick(members.size())]);  // a duplicate key
    std::string doc = object(members);
    if (chance(0.02)) doc = one_of({"[1, 2]", "5", R"("text")", "null"}, {});
    if (chance(0.15)) doc = mutate(doc);
    return doc;
  }

  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  std::size_t pick(std::size_t n) { return static_cast<std::size_t>(rng_() % n); }

 private:
  std::mt19937_64 rng_;
  std::size_t states_ = 1, actions_ = 1;

  std::string one_of(std::vector<std::string> usual, std::vector<std::string> rare, double p_rare = 0.1) {
    if (!rare.empty() && chance(p_rare)) return rare[pick(rare.size())];
    return usual[pick(usual.size())];
  }
  std::string space() { return chance(0.3) ? one_of({" ", "\n  ", "\t", "\r\n"}, {}) : ""; }
  std::string object(std::vector<std::string> members) {
    std::shuffle(members.begin(), members.end(), rng_);
    std::string out = "{" + space();
    for (std::size_t i = 0; i < members.size(); ++i) out += (i ? "," + space() : "") + members[i];
    return out + space() + "}";
  }
  std::string array(const std::vector<std::string>& items) {
    std::string out = "[";
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," + space() : "") + items[i];
    return out + "]";
  }
  std::size_t count(std::size_t n) { return chance(0.04) ? (chance(0.5) ? n + 1 : n - 1) : n; }

  std::string number() {
    return one_of({"0", "1", "0.5", "0.25", "-2", R"("1/3")", "7", "2.5e-3", "1E2", R"("0.125")", "-0", "0.001"},
                  {"null", "true", R"("x")", "[1]", "{}", R"("NaN")", R"("Infinity")", R"("1/0")", "1e-20000",
                   "123456789012345678901234567890", R"("-6/4")", "0.1000000000000000000001", R"("1e99999")",
                   R"("\u0031/2")", R"(" 1")"},
                  0.01);
  }

  std::string mdp() {
    std::vector<std::string> members;
    if (!chance(0.03)) members.push_back(R"("gamma": )" + one_of({"0.9", R"("1/2")", "0", "0.5e0", "9e-1"}, {"1", "-0.1", R"("NaN")", "true", "[0.5]", R"("1/0")", "1.5"}));
    if (!chance(0.03)) {
      std::vector<std::string> rows;
      for (std::size_t s = 0, n = count(states_); s < n; ++s) {
        std::vector<std::string> values;
        for (std::size_t a = 0, m = count(actions_); a < m; ++a) values.push_back(number());
        rows.push_back(chance(0.02) ? one_of({"{}", "5", "null"}, {}) : array(values));
      }
      members.push_back(R"("reward": )" + (chance(0.02) ? one_of({"{}", "7", "[]"}, {}) : array(rows)));
    }
    if (!chance(0.03)) {
      std::vector<std::string> blocks;
      for (std::size_t s = 0, n = count(states_); s < n; ++s) {
        std::vector<std::string> rows;
        for (std::size_t a = 0, m = count(actions_); a < m; ++a) rows.push_back(row());
        blocks.push_back(chance(0.02) ? one_of({"{}", "5"}, {}) : array(rows));
      }
      members.push_back(R"("transition": )" + (chance(0.02) ? one_of({"{}", "null"}, {}) : array(blocks)));
    }
    if (chance(0.03)) members.push_back(one_of({R"("Gamma": 1)", R"("rewards": [])", R"("": 1)"}, {}));
    if (chance(0.02) && !members.empty()) members.push_back(members[pick(members.size())]);
    return chance(0.02) ? one_of({"[]", "5", "null"}, {}) : object(members);
  }

  // A distribution in thousandths (some entries zero), then now and then spoilt.
  std::string row() {
    if (chance(0.02)) return one_of({"5", "null", R"("x")", "true"}, {});
    std::vector<Rational> q(states_, 0);
    long left = 1000;
    for (std::size_t s = 0; s < states_; ++s) {
      const long units = s + 1 == states_ ? left : static_cast<long>(pick(static_cast<std::size_t>(left) + 1));
      left -= units;
      q[s] = Rational(units, 1000);
    }
    std::vector<std::string> text;
    for (const auto& x : q) text.push_back(decimal(x));
    if (chance(0.04)) text[pick(states_)] = one_of({"0.001", "-0.5", R"("1/3")", "null", "2", R"("x")", "0.4000000000000000000001"}, {});
    const bool dense = chance(0.5);
    if (dense) {
      if (chance(0.03)) text.push_back("0");
      if (chance(0.03) && text.size() > 1) text.pop_back();
      return array(text);
    }
    std::vector<std::string> members;
    for (std::size_t s = 0; s < states_; ++s)
      if (q[s] != 0 || chance(0.2)) members.push_back("\"" + std::to_string(s) + "\": " + text[s]);
    if (chance(0.05)) members.push_back(one_of({R"("7": 0)", R"("01": 0)", R"("x": 0.5)", R"("-1": 0)", R"("": 0)", R"("3": 0.1)"}, {}));
    if (chance(0.02) && !members.empty()) members.push_back(members[pick(members.size())]);
    return object(members);
  }

  static std::string decimal(const Rational& x) {
    // thousandths: "0.125", "1", "0"
    Integer n = numerator(x) * (1000 / denominator(x));
    std::string digits = n.str();
    if (n == 0) return "0";
    if (n == 1000) return "1";
    while (digits.size() < 3) digits = "0" + digits;
    return "0." + digits;
  }

  std::string mutate(std::string doc) {
    const std::size_t at = pick(doc.size() + 1);
    switch (pick(7)) {
      case 0: return doc.substr(0, at);  // truncated
      case 1: return at < doc.size() ? doc.erase(at, 1) : doc;
      case 2: return doc.insert(at, std::string(1, "{}[],:\"0-x \\\x80\x01e."[pick(17)]));
      case 3: return doc + one_of({" x", ",", "{}", " ", "\n"}, {});
      case 4: return doc.insert(at, std::string(70, '['));  // too deep, or unbalanced
      case 5: return "\xef\xbb\xbf" + doc;
      default: {
        const std::size_t len = pick(8);
        return doc.insert(at, doc.substr(at, len));
      }
    }
  }
};

}  // namespace

TEST_CASE("the one-pass reader agrees with the DOM reader on generated documents") {
  DocumentMaker maker(20261214);
  std::size_t accepted = 0, rejected = 0, skipped = 0;
  for (int i = 0; i < 4000; ++i) {
    const std::string doc = maker.document();
    ParseOptions o;
    o.normalize = maker.chance(0.2);
    o.default_name = maker.chance(0.9) ? "default" : "../bad";
    switch (agree(doc, o)) {
      case Agreement::accepted: ++accepted; break;
      case Agreement::rejected: ++rejected; break;
      case Agreement::skipped: ++skipped; break;
    }
  }
  // Both outcomes are exercised in numbers, so the agreement means something.
  CHECK(accepted > 300);
  CHECK(rejected > 1500);
  CHECK(skipped < 50);
}

TEST_CASE("the one-pass reader agrees on every rule's document") {
  const std::string valid = R"({"format": "ttql-mdp-pair/1", "name": "t",
  "source": {"gamma": "1/2", "reward": [[1, 0], [0, 0.5]], "transition": [[[1, 0], {"1": 1}], [{"1": 1}, [0.5, 0.5]]]},
  "target": {"gamma": 0.6, "reward": [[0.9, 0], [0, 0.5]], "transition": [[[1, 0], {"1": 1}], [{"1": 1}, {"0": 0.6, "1": 0.4}]]}})";
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = valid;
    const auto at = s.find(from);
    REQUIRE(at != std::string::npos);
    return s.replace(at, from.size(), to);
  };
  const std::vector<std::string> docs = {
      valid,
      with(R"("name": "t",)", R"("name": "t", "extra": 1,)"),
      with(R"("gamma": 0.6,)", ""),
      with("ttql-mdp-pair/1", "ttql-mdp-pair/2"),
      with(R"({"0": 0.6, "1": 0.4})", R"({"0": 0.6, "2": 0.4})"),
      with(R"({"0": 0.6, "1": 0.4})", R"({"0": 0.6, "01": 0.4})"),
      with(R"({"0": 0.6, "1": 0.4})", R"({"2": "x", "0": 0.6})"),  // the key is checked before the value
      with(R"({"0": 0.6, "1": 0.4})", R"({"0": 0.6, "1": 0.4000000000000000000001})"),
      with("[0.5, 0.5]", "[1.5, -0.5]"),
      with(R"([[0.9, 0], [0, 0.5]])", R"([[0.9, 0], [0]])"),
      with(R"([[0.9, 0], [0, 0.5]])", R"([[0.9, 0], [0, "x"]])"),
      // a fault in state 1's rewards comes after one in state 0's rows, whatever the text order
      with(R"("reward": [[1, 0], [0, 0.5]], "transition": [[[1, 0], {"1": 1}])",
           R"("reward": [[1, 0], [0, "y"]], "transition": [[[1, 0.5], {"1": 1}])"),
      // the target's faults come after the source's, even when it is written first
      R"({"target": {"gamma": 2, "reward": [[1]], "transition": [[[1]]]}, "source": {"gamma": 0.5, "reward": [[1]], "transition": [[[0.5]]]}})",
      R"({"source": {"transition": [[[0.5]]], "gamma": 0.5, "reward": [[1], [2]]}, "target": {"gamma": 0.5, "reward": [[1]], "transition": [[[1]]]}})",
      R"({"source": {"gamma": 0.5, "reward": [], "transition": []}, "target": 5})",
      R"({"source": {"gamma": 0.5, "reward": [[]], "transition": [[]]}, "target": 5})",
      R"({"a": {"b": [1, 2, ]}})",
      R"({"source": {"gamma": 0.5, "gamma": 0.6}})",
      R"({"a/b": {"c~d": 1, "c~d": 2}})",
      R"({"": {"x": 1 2}})",
      std::string(100, '[') + std::string(100, ']'),
      "",
      "{\"name\": \"\xff\"}",
      R"({"name": "\ud800"})",
      R"({"name": "\u0074", "source": 1, "target": 2})",
  };
  for (const auto& doc : docs)
    for (bool normalize : {false, true}) {
      ParseOptions o;
      o.normalize = normalize;
      o.default_name = "default";
      agree(doc, o);
    }
}

TEST_CASE("the one-pass reader agrees on rows with many keys") {
  // Past 16 keys an object's duplicate check moves to a hash set.
  auto doc = [](const std::string& extra) {
    std::string row = "{";
    for (int s = 0; s < 40; ++s) row += (s ? ", \"" : "\"") + std::to_string(s) + "\": 0.025";
    row += extra + "}";
    std::string rewards = "[", rows = "[";
    for (int s = 0; s < 40; ++s) {
      rewards += std::string(s ? ", " : "") + "[1]";
      rows += std::string(s ? ", " : "") + "[" + row + "]";
    }
    const std::string mdp = R"({"gamma": 0.5, "reward": )" + rewards + R"(], "transition": )" + rows + "]}";
    return R"({"source": )" + mdp + R"(, "target": )" + mdp + "}";
  };
  CHECK(agree(doc(""), ParseOptions{false, "x"}) == Agreement::accepted);
  CHECK(agree(doc(R"(, "7": 0.5)"), ParseOptions{false, "x"}) == Agreement::rejected);  // a duplicate key
  CHECK(agree(doc(R"(, "40": 0)"), ParseOptions{false, "x"}) == Agreement::rejected);   // out of range
}

TEST_CASE("the one-pass reader agrees on the generator's dense pairs") {
  for (const char* differ : {"gamma", "r", "P", "all"}) {
    RandomPairSpec spec;
    spec.seed = 7;
    spec.states = 6;
    spec.actions = 3;
    spec.differ = differ;
    spec.name = "g";
    REQUIRE(agree(random_pair_document(spec), ParseOptions{}) == Agreement::accepted);
  }
}

TEST_CASE("numbers beyond double range are read exactly from their text") {
  const MdpPair p = read_mdp_pair(R"({"source": {"gamma": 0.5, "reward": [[1e400]], "transition": [[[1]]]},
      "target": {"gamma": "1/3", "reward": [[-2.5E-400]], "transition": [[{"0": 1.0}]]}})", ParseOptions{false, "x"});
  Integer big;
  mpz_ui_pow_ui(big.backend().data(), 10, 400);
  CHECK(p.source.reward[0] == Rational(big));
  CHECK(p.target.reward[0] == Rational(-5, 2) / Rational(big));
  CHECK(p.target.gamma == Rational(1, 3));
}

TEST_CASE("short decimals take the fast path and equal parse_rational's value") {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20000; ++i) {
    std::string text = (rng() % 4 == 0 ? "-" : "") + std::to_string(rng() % 100000000000ull);
    if (rng() % 2) text += "." + std::string(rng() % 12, '0') + std::to_string(rng() % 1000000);
    if (rng() % 3 == 0) text += (rng() % 2 ? "e" : "E") + std::string(rng() % 2 ? "-" : "+") + std::to_string(rng() % 25);
    std::string why;
    const auto slow = parse_rational(text, why);
    REQUIRE(slow);
    ShortDecimal d;
    if (!parse_short_decimal(text, d)) continue;
    Rational fast;
    assign_short_decimal(fast, d);
    INFO(text);
    CHECK(fast == *slow);
    CHECK(numerator(fast) == numerator(*slow));  // canonical, like parse_rational's
    CHECK(denominator(fast) == denominator(*slow));
  }
  ShortDecimal d;
  CHECK(parse_short_decimal("0.0001", d));
  CHECK((d.mantissa == 1 && d.exponent == -4));
  CHECK_FALSE(parse_short_decimal("12345678901234567890", d));  // 20 digits: the exact slow path
  CHECK_FALSE(parse_short_decimal("0e20000", d));               // parse_rational rejects it
  CHECK_FALSE(parse_short_decimal("1/2", d));
  CHECK_FALSE(parse_short_decimal("1.", d));
  CHECK_FALSE(parse_short_decimal(".5", d));
  CHECK_FALSE(parse_short_decimal("1e-20", d));
}
