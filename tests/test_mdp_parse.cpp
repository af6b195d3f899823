// One test per input rule of docs/input-format.md: the error names the JSON pointer.
#include <catch2/catch.hpp>

#include "ttql/mdp/mdp.hpp"
#include "ttql/mdp/pair_reader.hpp"
#include "dom_pair_reader.hpp"

using namespace ttql;

namespace {

const std::string kValid = R"({
  "format": "ttql-mdp-pair/1",
  "name": "t",
  "source": {"gamma": "1/2", "reward": [[1, 0], [0, 0.5]],
             "transition": [[[1, 0], {"1": 1}], [{"1": 1}, [0.5, 0.5]]]},
  "target": {"gamma": 0.6, "reward": [[0.9, 0], [0, 0.5]],
             "transition": [[[1, 0], {"1": 1}], [{"1": 1}, {"0": 0.6, "1": 0.4}]]}
})";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

MdpPair parse(const std::string& text, bool normalize = false, const Rational& tolerance = kDefaultNormalizeTolerance) {
  ParseOptions o;
  o.normalize = normalize;
  o.normalize_tolerance = tolerance;
  o.default_name = "default";
  return parse_mdp_pair(read_json_strict(text), o);
}

// Asserts rejection at `pointer` with a reason containing `words`.
void rejected(const std::string& text, const std::string& pointer, const std::string& words) {
  try {
    parse(text);
  } catch (const InputError& e) {
    CHECK(e.pointer == pointer);
    CHECK_THAT(e.reason, Catch::Contains(words));
    return;
  }
  FAIL("accepted input that should be rejected at " << pointer);
}

}  // namespace

TEST_CASE("a valid pair is read exactly with dense and sparse rows alike") {
  MdpPair p = parse(kValid);
  CHECK(p.name == "t");
  CHECK(p.source.states == 2);
  CHECK(p.source.actions == 2);
  CHECK(p.source.gamma == Rational(1, 2));
  CHECK(p.target.gamma == Rational(3, 5));
  CHECK(p.target.reward[0] == Rational(9, 10));
  REQUIRE(p.target.rows[3].size() == 2);
  CHECK(p.target.rows[3][0].probability == Rational(3, 5));
  // dense zero entries are dropped
  CHECK(p.source.rows[0].size() == 1);
}

TEST_CASE("the minimal document has only source and target") {
  std::string minimal = replaced(replaced(kValid, R"("format": "ttql-mdp-pair/1",)", ""), R"("name": "t",)", "");
  CHECK(parse(minimal).name == "default");
}

TEST_CASE("unknown keys are rejected") {
  rejected(replaced(kValid, R"("name": "t",)", R"("name": "t", "extra": 1,)"), "/extra", "unknown key");
  rejected(replaced(kValid, R"("gamma": 0.6,)", R"("gamma": 0.6, "Gamma": 1,)"), "/target/Gamma", "unknown key");
}

TEST_CASE("missing keys are rejected") {
  rejected(replaced(kValid, R"("gamma": 0.6,)", ""), "/target/gamma", "missing");
}

TEST_CASE("an unsupported format version is rejected") {
  rejected(replaced(kValid, "ttql-mdp-pair/1", "ttql-mdp-pair/2"), "/format", "unsupported format");
}

TEST_CASE("names that are not safe directory names are rejected") {
  rejected(replaced(kValid, R"("name": "t")", R"("name": "../x")"), "/name", "must be");
}

TEST_CASE("wrong shapes are rejected") {
  rejected(replaced(kValid, R"("reward": [[0.9, 0], [0, 0.5]])", R"("reward": [[0.9, 0]])"), "/target/reward",
           "expected 2 reward rows");
  rejected(replaced(kValid, R"("reward": [[0.9, 0], [0, 0.5]])", R"("reward": [[0.9, 0], [0]])"), "/target/reward/1",
           "state 1 has 1 choice(s) in the target but 2 in the source");
  rejected(replaced(kValid, "[[1, 0], {\"1\": 1}], [{\"1\": 1}, [0.5, 0.5]]", "[[1, 0, 0], {\"1\": 1}], [{\"1\": 1}, [0.5, 0.5]]"),
           "/source/transition/0/0", "expected 2 probabilities");
  rejected(replaced(kValid, R"("gamma": "1/2")", R"("gamma": [0.5])"), "/source/gamma", "expected a number");
  rejected(replaced(kValid, "[{\"1\": 1}, [0.5, 0.5]]]},", "[{\"1\": 1}, 0.5]]},"), "/source/transition/1/1",
           "must be an array");
}

TEST_CASE("state indices out of range or malformed are rejected") {
  rejected(replaced(kValid, R"({"0": 0.6, "1": 0.4})", R"({"0": 0.6, "2": 0.4})"), "/target/transition/1/1/2",
           "out of range");
  rejected(replaced(kValid, R"({"0": 0.6, "1": 0.4})", R"({"0": 0.6, "01": 0.4})"), "/target/transition/1/1/01",
           "not a state index");
}

TEST_CASE("negative probabilities are rejected") {
  rejected(replaced(kValid, "[0.5, 0.5]", "[1.5, -0.5]"), "/source/transition/1/1/1", "negative probability");
}

TEST_CASE("rows whose exact sum is not 1 are rejected") {
  rejected(replaced(kValid, R"({"0": 0.6, "1": 0.4})", R"({"0": 0.6, "1": 0.4000000000000000000001})"),
           "/target/transition/1/1", "not exactly 1");
}

TEST_CASE("a row sum of 10^4 digits is named by an excerpt, by both readers") {
  // 0.5 + (0.5 + 10^-9000): the sum (10^9000 + 1) / 10^9000 has 18003 characters
  const std::string long_sum = replaced(kValid, "[0.5, 0.5]", "[0.5, \"0.5" + std::string(8998, '0') + "1\"]");
  for (bool one_pass : {false, true}) {
    try {
      if (one_pass) read_mdp_pair(long_sum, ParseOptions{});
      else parse(long_sum);
      FAIL("accepted a row summing to 1 + 10^-9000");
    } catch (const InputError& e) {
      CHECK(e.pointer == "/source/transition/1/1");
      CHECK_THAT(e.reason, Catch::StartsWith("probabilities sum to 1000") && Catch::Contains("... (18003 characters)"));
      CHECK(e.reason.size() < 200);
    }
  }
}

TEST_CASE("sums are exact so 0.1 + 0.2 + 0.7 is 1") {
  std::string doc = R"({"source": {"gamma": 0, "reward": [[0],[0],[0]], "transition": [[[0.1, 0.2, 0.7]],[[0.1, 0.2, 0.7]],[[0.1, 0.2, 0.7]]]},
                        "target": {"gamma": 0, "reward": [[0],[0],[0]], "transition": [[[0.1, 0.2, 0.7]],[[0.1, 0.2, 0.7]],[[0.1, 0.2, 0.7]]]}})";
  CHECK(parse(doc).source.rows[0].size() == 3);
}

TEST_CASE("the normalize option rescales rows exactly") {
  std::string doc = replaced(kValid, "[0.5, 0.5]", "[1, 3]");
  rejected(doc, "/source/transition/1/1", "not exactly 1");
  // A sum of 4 is beyond the default tolerance (10^-6): refused, not rescaled.
  try {
    parse(doc, true);
    FAIL("a row summing to 4 was rescaled under the default tolerance");
  } catch (const InputError& e) {
    CHECK(e.pointer == "/source/transition/1/1");
    CHECK_THAT(e.what(), Catch::Contains("further from 1 than --normalize rescales"));
  }
  // Within a tolerance of 3 it is rescaled exactly, and recorded.
  MdpPair p = parse(doc, true, Rational(3));
  CHECK(p.normalized);
  CHECK(p.normalization == NormalizationRecord{1, Rational(3), Rational(3)});
  CHECK(p.source.rows[3][0].probability == Rational(1, 4));
  CHECK(p.source.rows[3][1].probability == Rational(3, 4));
  try {
    parse(replaced(kValid, "[0.5, 0.5]", "[0, 0]"), true, Rational(3));
    FAIL("an all-zero row was normalized");
  } catch (const InputError& e) {
    CHECK(e.pointer == "/source/transition/1/1");
  }
}

TEST_CASE("gamma outside the unit interval is rejected") {
  rejected(replaced(kValid, R"("gamma": 0.6)", R"("gamma": 1)"), "/target/gamma", "outside [0, 1)");
  rejected(replaced(kValid, R"("gamma": 0.6)", R"("gamma": -0.1)"), "/target/gamma", "outside [0, 1)");
  CHECK(parse(replaced(kValid, R"("gamma": 0.6)", R"("gamma": 0)")).target.gamma == 0);
}

TEST_CASE("NaN and Inf and other non-numbers in number places are rejected") {
  rejected(replaced(kValid, R"("gamma": 0.6)", R"("gamma": "NaN")"), "/target/gamma", "not an exact rational");
  rejected(replaced(kValid, R"([[0.9, 0], [0, 0.5]])", R"([["Infinity", 0], [0, 0.5]])"), "/target/reward/0/0",
           "not an exact rational");
  rejected(replaced(kValid, R"([[0.9, 0], [0, 0.5]])", R"([[true, 0], [0, 0.5]])"), "/target/reward/0/0",
           "expected a number");
  rejected(replaced(kValid, R"("gamma": 0.6)", R"("gamma": "1/0")"), "/target/gamma", "zero denominator");
}

TEST_CASE("numeric strings are exact rationals") {
  MdpPair p = parse(replaced(kValid, R"([[0.9, 0], [0, 0.5]])", R"([["1/3", "2.5e-3"], [0, 0.5]])"));
  CHECK(p.target.reward[0] == Rational(1, 3));
  CHECK(p.target.reward[1] == Rational(1, 400));
}
