// The Coq script generator: literals, which instances get a script, and what is reported
// as not covered. Whether the scripts prove their claims is tested by coqc itself
// (tests/coq_mutations.sh and the coq_proofs_and_certificates CTest).
#include <catch2/catch.hpp>

#include "test_support.hpp"
#include "ttql/coq/coq_export.hpp"

using namespace ttql;
using test::Q;

TEST_CASE("coq literals are exact") {
  CHECK(coq_q(Q("1/4")) == "(1 # 4)");
  CHECK(coq_q(Q("-1/2")) == "(-1 # 2)");
  CHECK(coq_r(Q("393/380")) == "(393 / 380)");
  CHECK(coq_r(Q("-7")) == "(-7)");
  CHECK(coq_q(Q("12345678901234567890123/10")) == "(12345678901234567890123 # 10)");
}

RateSeries thm1_series(std::vector<RateRow> rows) {
  RateSeries s;
  s.theorem = "thm1";
  s.form = "rhs";
  s.ratio = "3/5";
  s.thm1 = RateSeries::Thm1Constants{1, Rational(1, 20), {}, 0, 0};
  s.rows = std::move(rows);
  return s;
}

TEST_CASE("thm1 coq: undecided rows and rows beyond the exact range are reported and not scripted") {
  auto script = coq_rates(thm1_series({RateRow{3, 3, {Q("1/2"), Q("3/4")}, {}, Verdict::holds, {}},
                                       RateRow{4, 4, {}, {}, Verdict::undecided, {}}, RateRow{100, 100, {}, {}, Verdict::holds, {}},
                                       RateRow{1000, 1000, {}, {}, Verdict::holds, {}}}),
                          "thm1-rhs-c3_5.json");
  REQUIRE(script);
  CHECK(script->file == "thm1_rhs_c3_5.v");
  CHECK(script->text.find("Theorem thm1_rhs_n3 : (1 / 2) <= thm1_rhs (fun _ => c) (1) (1 / 20) 3 <= (3 / 4).") !=
        std::string::npos);
  CHECK(script->text.find("thm1_rhs_n4") == std::string::npos);
  CHECK(script->text.find("thm1_rhs_n100") == std::string::npos);
  REQUIRE(script->not_covered.size() == 2);
  CHECK(script->not_covered[0] == "n = 4: undecided");
  CHECK(script->not_covered[1].rfind("n = 100..1000 (2 rows): n > 8", 0) == 0);
}

TEST_CASE("thm1 coq: a range row gets no script, even within n <= 8, and is reported with its n") {
  auto script = coq_rates(thm1_series({RateRow{2, 2, {Q("1/2"), Q("3/4")}, {}, Verdict::holds, {}},
                                       RateRow{3, 5, {Q("1/2"), Q("3/4")}, {}, Verdict::holds, {}},
                                       RateRow{9, 2000, {}, {}, Verdict::holds, {}}}),
                          "thm1-rhs-c3_5.json");
  REQUIRE(script);
  CHECK(script->text.find("thm1_rhs_n2 ") != std::string::npos);
  CHECK(script->text.find("thm1_rhs_n3") == std::string::npos);
  REQUIRE(script->not_covered.size() == 2);
  CHECK(script->not_covered[0] == "n = 3..5 (1 rows): a range row (its hull is no value at one n)");
  CHECK(script->not_covered[1].rfind("n = 9..2000 (1 rows): n > 8", 0) == 0);
}

TEST_CASE("rates coq: results that Paper.v proves for every n get no per-certificate script, and say why") {
  for (const char* theorem : {"thm3", "thm2", "lemma2"}) {
    RateSeries s;
    s.theorem = theorem;
    s.form = std::string(theorem) == "thm3" ? "middle" : "printed";
    s.ratio = "1/2";
    s.rows = {RateRow{3, 3, {}, {}, Verdict::holds, {}}};
    CHECK_FALSE(coq_rates(s, "x.json").has_value());
    CHECK_THAT(coq_rates_why_none(s), Catch::Contains("Paper."));
  }
  // A thm1 series whose every row is out of reach gets no script either, with its reason.
  const RateSeries far = thm1_series({RateRow{100, 100, {}, {}, Verdict::holds, {}}});
  CHECK_FALSE(coq_rates(far, "x.json").has_value());
  CHECK(coq_rates_why_none(far) == "no row has a Coq proof");
}

TEST_CASE("coq report lists the scripts and the notes") {
  std::vector<std::pair<std::string, std::string>> files{{"b.v", ""}, {"a.json", ""}, {"a.v", ""}};
  const std::string line = add_coq_report(files, {"x.json: undecided"});
  CHECK(line == "coq: 2 proof scripts; 1 certificates or rows without one (coq-report.txt)\n");
  REQUIRE(files.back().first == "coq-report.txt");
  CHECK(files.back().second.find("a.v\nb.v\n") != std::string::npos);
  CHECK(files.back().second.find("x.json: undecided\n") != std::string::npos);
}
