// Verdicts of the rates results at boundary cases, against hand computation.
#include <catch2/catch.hpp>

#include "test_support.hpp"
#include <algorithm>
#include <cmath>
#include <iterator>

#include "ttql/rates/rates_endpoints.hpp"
#include "ttql/rates/rate_blocks.hpp"
#include "ttql/rates/rate_ranges.hpp"
#include "ttql/rates/rates_instances.hpp"
#include "ttql/documents/rate_documents.hpp"
#include "ttql/core/errors.hpp"
#include "ttql/core/comma_list.hpp"
#include "ttql/core/rational.hpp"

using namespace ttql;

namespace {
const RateSeries& find(const std::vector<RateSeries>& all, const std::string& theorem, const std::string& form) {
  for (const auto& s : all)
    if (s.theorem == theorem && s.form == form) return s;
  throw std::logic_error("no series " + theorem + "/" + form);
}
const RateRow& row_of(const RateSeries& s, std::uint64_t n) {  // the row (single or range) holding n
  // rows ascending and disjoint: the last row starting at or below n
  auto it = std::upper_bound(s.rows.begin(), s.rows.end(), n, [](std::uint64_t m, const RateRow& r) { return m < r.n; });
  if (it == s.rows.begin() || std::prev(it)->last < n) throw std::logic_error("no row n = " + std::to_string(n));
  return *std::prev(it);
}
Verdict at(const RateSeries& s, std::uint64_t n) { return row_of(s, n).verdict; }
}  // namespace

TEST_CASE("n ranges parse and reject bad text") {
  CHECK(parse_n_range("1..3,7,logspace:10..1000:3") == std::vector<std::uint64_t>{1, 2, 3, 7, 10, 100, 1000});
  CHECK(parse_n_range("5,5,2") == std::vector<std::uint64_t>{2, 5});
  for (const char* bad : {"0", "5..2", "x", "logspace:1..2", "1..", "", "-3", "1,", ",1", "1,,2"})
    CHECK_THROWS_AS(parse_n_range(bad), std::invalid_argument);
  CHECK(split_commas("1,,2") == std::vector<std::string>{"1", "", "2"});
  CHECK(split_commas("") == std::vector<std::string>{""});
  CHECK(split_commas("a") == std::vector<std::string>{"a"});
}

TEST_CASE("c = 1/2: the printed Theorem 2 fails at n = 2, 3 and holds from 4") {
  auto all = decide_rates(DiscountedRatios{Rational(1, 2), {}}, {1, 2, 3, 4, 50}, RatesOptions{});
  const RateSeries& printed = find(all, "thm2", "printed");
  CHECK(printed.outside_domain.empty());       // (n-2)^(2c) = (n-2)^1 is defined at n = 1
  CHECK(at(printed, 1) == Verdict::violated);  // bound (-1)/1 e (1 + ln 1) = -e < S_1 = 1
  CHECK(at(printed, 2) == Verdict::violated);  // bound 0 < S_2
  CHECK(at(printed, 3) == Verdict::violated);  // e/9 (1 + ln 3) = 0.634 < S_3 = 0.675
  CHECK(at(printed, 4) == Verdict::holds);
  CHECK(at(printed, 50) == Verdict::holds);
  const RateSeries& middle = find(all, "thm3", "middle");
  CHECK(at(middle, 1) == Verdict::violated);  // alpha_1 = 1 > 0^c ...= 0
  CHECK(at(middle, 2) == Verdict::violated);  // (1+c)/2 > (1+c)/2 e^((0.5 - ln 2) c)
  CHECK(at(middle, 3) == Verdict::holds);
  CHECK(at(find(all, "thm3", "final"), 1) == Verdict::holds);
  CHECK(at(find(all, "thm2", "intermediate"), 3) == Verdict::violated);
  CHECK(at(find(all, "thm2", "intermediate"), 4) == Verdict::holds);
}

TEST_CASE("c = 0: every bound is tight and holds exactly") {
  auto all = decide_rates(DiscountedRatios{Rational(0), {}}, {1, 2, 3, 1000}, RatesOptions{});
  for (const auto& s : all) {
    if (s.theorem == "thm1") continue;
    for (const auto& r : s.rows) {
      INFO(s.theorem << " " << s.form << " n = " << r.n);
      CHECK(r.verdict == Verdict::holds);
      if (s.theorem != "corollary") CHECK(r.lhs.hi == r.rhs.lo);  // alpha_n = S_n = bound = 1/n
    }
  }
}

TEST_CASE("Theorem 1's right-hand side encloses alpha_n E_1 + sqrt(ln(1/delta) S_n / 2)") {
  RatesOptions o;
  o.e1 = Rational(3, 2);
  o.delta = Rational(1, 10);
  auto all = decide_rates(DiscountedRatios{Rational(0), {}}, {4}, o);
  const RateRow& r = find(all, "thm1", "rhs").rows.at(0);
  const double expected = 1.5 / 4 + std::sqrt(std::log(10.0) * 0.25 / 2);
  CHECK(r.rhs.lo.convert_to<double>() <= expected + 1e-12);
  CHECK(r.rhs.hi.convert_to<double>() >= expected - 1e-12);
  CHECK(Rational(r.rhs.hi - r.rhs.lo) < Rational(Integer(1), decimal_integer("100000000000000000000")));
}

TEST_CASE("the corrected Theorem 1 encloses alpha_n E_1 + range sqrt(ln(2 pairs / delta) S_n / 2)") {
  // c = 0: alpha_n = S_n = 1/n exactly. pairs = 4, delta = 1/20, range = 9: ln(160); the
  // values below are python's decimal module at 40 digits, 1/n + 9 sqrt(ln(160)/(2n)).
  RatesOptions o;
  o.pairs = 4;
  o.range = 9;
  auto all = decide_rates(DiscountedRatios{Rational(0), {}}, {1, 2, 4}, o);
  const RateSeries& s = find(all, "thm1", "corrected");
  REQUIRE(s.thm1);
  CHECK(s.thm1->pairs == 4);
  CHECK(s.thm1->range == 9);
  const char* expected[] = {"1533682459671492215638630750746367387962/100000000000000000000000000000000000000",
                            "1063766589301921091695420306628468091749/100000000000000000000000000000000000000",
                            "7418412298357461078193153753731836939810/1000000000000000000000000000000000000000"};
  const Rational ulp40 = test::Q("1/1000000000000000000000000000000000000000");  // the decimal's last digit
  for (std::size_t i = 0; i < 3; ++i) {
    const Rational x = test::Q(expected[i]);
    const RateRow& r = s.rows.at(i);
    INFO("n = " << r.n);
    CHECK(r.lhs.lo <= x + ulp40);
    CHECK(r.lhs.hi >= x - ulp40);
    CHECK(Rational(r.lhs.hi - r.lhs.lo) < test::Q("1/100000000000000000000"));
  }
  // range = 0: the sampling term vanishes and the enclosure contains 1/n exactly.
  o.range = 0;
  const auto without_range = decide_rates(DiscountedRatios{Rational(0), {}}, {1, 2, 4}, o);
  const RateSeries& zero = find(without_range, "thm1", "corrected");
  for (const RateRow& r : zero.rows) {
    CHECK(r.lhs.lo <= Rational(1, r.n));
    CHECK(r.lhs.hi >= Rational(1, r.n));
  }
  // pairs = 0 (the default) writes no corrected series.
  CHECK_THROWS_AS(find(decide_rates(DiscountedRatios{Rational(0), {}}, {1}, RatesOptions{}), "thm1", "corrected"),
                  std::logic_error);
}

TEST_CASE("explicit beta sequences give Theorem 1 only, within the sequence") {
  DiscountedRatios seq{0, {Rational(1, 2), Rational(1, 4), Rational(1, 8)}};
  auto all = decide_rates(seq, {1, 2, 3, 4}, RatesOptions{});
  REQUIRE(all.size() == 1);
  RatesOptions corrected;
  corrected.pairs = 2;
  corrected.range = 1;
  CHECK(decide_rates(seq, {1, 2, 3, 4}, corrected).size() == 2);  // thm1 rhs and corrected
  CHECK(all[0].rows.size() == 4);
  CHECK_THROWS_AS(decide_rates(seq, {5}, RatesOptions{}), std::invalid_argument);
}

TEST_CASE("the harmonic-sum lemma: hypothesis and conclusion are decided separately") {
  RateSeries s = decide_lemma2({{1, 1}, {2, 10}, {1, 1000000}}, 128);
  REQUIRE(s.rows.size() == 6);
  CHECK(s.rows[0].verdict == Verdict::violated);  // a < b fails for a = b = 1
  CHECK(s.rows[1].verdict == Verdict::holds);     // 1 <= 1 + 0
  CHECK(s.rows[2].verdict == Verdict::holds);
  CHECK(s.rows[3].verdict == Verdict::holds);
  CHECK(s.rows[5].verdict == Verdict::holds);  // Euler-Maclaurin route
}

TEST_CASE("consecutive n with one verdict merge into one run") {
  auto all = decide_rates(DiscountedRatios{Rational(9, 10), {}}, {1, 2, 3, 4, 5}, RatesOptions{});
  auto runs = merge_runs(find(all, "thm3", "middle"));
  REQUIRE(runs.size() == 2);
  CHECK(runs[0].first == 1);
  CHECK(runs[0].last == 2);
  CHECK(runs[0].verdict == Verdict::violated);
  CHECK(runs[1].first == 3);
  CHECK(runs[1].last == 5);
}

TEST_CASE("n = 1 of the intermediate bound: (-1)^(2c) is defined exactly when 2c is an integer") {
  auto rows_at_1 = [](const Rational& c) {
    auto all = decide_rates(DiscountedRatios{c, {}}, {1, 2}, RatesOptions{});
    return find(all, "thm2", "intermediate");
  };
  const RateSeries half = rows_at_1(Rational(1, 2));
  CHECK(half.outside_domain.empty());
  CHECK(at(half, 1) == Verdict::violated);  // (-1)^1 e^1 * 1 = -e < S_1 = 1
  CHECK(half.rows.at(0).rhs.hi < -2);
  const RateSeries one = rows_at_1(Rational(1));
  CHECK(at(one, 1) == Verdict::holds);  // (-1)^2 e^2 * 1 = e^2 >= 1
  CHECK(one.rows.at(0).rhs.lo > 7);
  const RateSeries three_halves = rows_at_1(Rational(3, 2));
  CHECK(at(three_halves, 1) == Verdict::violated);  // -e^3
  const RateSeries zero = rows_at_1(Rational(0));
  CHECK(at(zero, 1) == Verdict::holds);  // (-1)^0 * 1 * 1 = 1 = S_1
  CHECK((zero.rows.at(0).rhs.lo == 1 && zero.rows.at(0).rhs.hi == 1));
  const RateSeries third = rows_at_1(Rational(1, 3));
  CHECK(third.outside_domain == std::vector<std::uint64_t>{1});  // (-1)^(2/3): a real power of a negative base
  CHECK(third.rows.size() == 1);
}

namespace {
// Every endpoint of every row within the bound; returns the largest row scale seen.
std::uint64_t check_bounded(const std::vector<RateSeries>& all) {
  std::uint64_t largest = 0;
  for (const auto& s : all)
    for (const auto& r : s.rows) {
      INFO(s.theorem << " " << s.form << " n = " << r.n);
      for (const Rational* x : {&r.lhs.lo, &r.lhs.hi, &r.rhs.lo, &r.rhs.hi}) CHECK(fits_endpoint_bound(*x));
      for (const auto& [name, t] : r.terms) CHECK((fits_endpoint_bound(t.value.lo) && fits_endpoint_bound(t.value.hi)));
      largest = std::max(largest, r.scale);
    }
  return largest;
}
}  // namespace

TEST_CASE("large c (tiny target rewards): rows are scaled, endpoints stay bounded, verdicts as by hand") {
  // c = 5e8 is what R = 1e-9 gives; e^(2c) alone is beyond MPFR's default exponent range.
  auto all = decide_rates(DiscountedRatios{Rational(500000000), {}}, {1, 2, 3, 100, 100000}, RatesOptions{});
  CHECK(check_bounded(all) > 1000000);  // (n-1)^c at n = 10^5 is about 2^(8.3e9)
  const RateSeries& final_form = find(all, "thm3", "final");
  CHECK(at(final_form, 1) == Verdict::violated);  // alpha_1 = 1 > C1 = (1+c) e^(-0.19 c)
  CHECK(at(final_form, 2) == Verdict::holds);     // (1+c)/2 <= (1+c)/2 e^((ln 2 - 0.19) c)
  CHECK(at(find(all, "thm3", "middle"), 2) == Verdict::violated);
  for (const auto& s : all)
    for (const auto& r : s.rows) CHECK(r.verdict != Verdict::undecided);
}

TEST_CASE("tiny c: no exact rational blow-up, endpoints bounded") {
  const Rational c(Integer(1), decimal_integer("1" + std::string(300, '0')));  // 1e-300
  auto all = decide_rates(DiscountedRatios{c, {}}, {1, 2, 3, 8, 100, 1000000}, RatesOptions{});
  CHECK(check_bounded(all) == 0);
  CHECK(at(find(all, "thm3", "middle"), 1) == Verdict::violated);  // 0^c = 0 < alpha_1 = 1
}

TEST_CASE("c above 10^15 is refused with a reason, and 10^15 itself works") {
  const Rational limit = rational_from_u64(kMaxRatesC);
  CHECK_THROWS_WITH(decide_rates(DiscountedRatios{limit + Rational(1, 2), {}}, {1}, RatesOptions{}),
                    Catch::Contains("above 10^15"));
  auto all = decide_rates(DiscountedRatios{limit, {}}, {1, 2, 50}, RatesOptions{});
  check_bounded(all);
}

TEST_CASE("summary rows of scaled runs bring every row to the run's largest scale") {
  auto all = decide_rates(DiscountedRatios{Rational(100000), {}}, {2, 3, 4, 5}, RatesOptions{});
  const RateSeries& final_form = find(all, "thm3", "final");
  const Json rows = rate_summary_rows(final_form, "f.json");
  REQUIRE(rows.size() == 1);  // one run of 'holds'
  std::uint64_t largest = 0;
  for (const auto& r : final_form.rows) largest = std::max(largest, r.scale);
  REQUIRE(largest > 0);
  CHECK(rows[0]["scale"] == largest);
  // the hull's upper end is the last row's (the largest), brought to the same scale
  CHECK(rows[0]["rhs"]["hi"] == to_rational_string(final_form.rows.back().rhs.hi));
}

TEST_CASE("the n limit and its message agree: 10^18 is taken, 10^18 + 1 refused") {
  CHECK(parse_n_range("1000000000000") == std::vector<std::uint64_t>{1000000000000});  // 10^12, once refused
  CHECK(parse_n_range("1000000000000000000") == std::vector<std::uint64_t>{kMaxRatesN});
  for (const char* bad : {"1000000000000000001", "99999999999999999999", "18446744073709551616"}) {
    try {
      parse_n_range(bad);
      FAIL("accepted " << bad);
    } catch (const std::invalid_argument& e) {
      CHECK(std::string(e.what()).find("n <= 10^18") != std::string::npos);
    }
  }
}

TEST_CASE("range rows: every n of a range has the verdict the per-n path gives, and lies in its hull") {
  for (const Rational& c : {Rational(1, 2), Rational(9, 10), Rational(3, 2)}) {
    std::vector<std::uint64_t> all, odd, even;
    for (std::uint64_t n = 1; n <= 2000; ++n) all.push_back(n), (n % 2 ? odd : even).push_back(n);
    const DiscountedRatios ratios{c, {}};
    const auto ranged = decide_rates(ratios, all, RatesOptions{});
    // Isolated points: every n a row of its own, decided from its own enclosures.
    const auto per_odd = decide_rates(ratios, odd, RatesOptions{}), per_even = decide_rates(ratios, even, RatesOptions{});
    std::size_t changes = 0;
    for (std::size_t k = 0; k < ranged.size(); ++k) {
      const RateSeries& s = ranged[k];
      CHECK(s.rows.size() < (s.claims ? 16u : 1000u));  // claims: a handful of rows; values: cut at 2^-8
      for (std::uint64_t n = 1; n <= 2000; ++n) {
        if (std::find(s.outside_domain.begin(), s.outside_domain.end(), n) != s.outside_domain.end()) continue;
        const RateRow& single = row_of((n % 2 ? per_odd : per_even)[k], n);
        const RateRow& range = row_of(s, n);
        REQUIRE(single.n == single.last);
        if (s.claims && single.verdict != Verdict::undecided) CHECK(range.verdict == single.verdict);
        if (n > 1 && !s.rows.empty() && s.rows.front().n < n && at(s, n - 1) != range.verdict) ++changes;
        if (range.scale == 0 && single.scale == 0) {  // the range's hull holds n's own enclosure
          CHECK(range.lhs.lo <= single.lhs.lo);
          CHECK(single.lhs.hi <= range.lhs.hi);
          CHECK(range.rhs.lo <= single.rhs.lo);
          CHECK(single.rhs.hi <= range.rhs.hi);
        }
      }
    }
    CHECK(changes > 0);  // the sweep crosses verdict changes (n = 2 to 3 and 3 to 4)
  }
}

TEST_CASE("blocks: every n of a block-decided range has the per-n path's verdict and lies in its hull") {
  // block_scale 1: blocks of about n values from n = 9 on (wide: many replayed n by n), 64 and
  // the default 4096 (blocks from about n = 12288); the per-n oracle decides odd and even n apart.
  for (const std::uint64_t scale : {1, 64, 4096}) {
    const std::uint64_t top = scale == 4096 ? 16400 : 1500;
    for (const Rational& c : {Rational(1, 1000), Rational(1, 2), Rational(9, 10), Rational(3, 2)}) {
      if (scale == 4096 && (c == Rational(1, 2) || c == Rational(3, 2))) continue;  // the long sweep: two c
      std::vector<std::uint64_t> all, odd, even;
      for (std::uint64_t n = 1; n <= top; ++n) all.push_back(n), (n % 2 ? odd : even).push_back(n);
      const DiscountedRatios ratios{c, {}};
      RatesOptions blocked;
      blocked.block_scale = scale;
      const auto ranged = decide_rates(ratios, all, blocked);
      const auto per_odd = decide_rates(ratios, odd, RatesOptions{}), per_even = decide_rates(ratios, even, RatesOptions{});
      for (std::size_t k = 0; k < ranged.size(); ++k) {
        const RateSeries& s = ranged[k];
        INFO(s.theorem << "-" << s.form << " c = " << c.str() << " scale " << scale);
        CHECK(s.rows.size() < (s.claims ? 16u : 2000u));
        for (std::uint64_t n = 1; n <= top; ++n) {
          if (std::find(s.outside_domain.begin(), s.outside_domain.end(), n) != s.outside_domain.end()) continue;
          const RateRow& single = row_of((n % 2 ? per_odd : per_even)[k], n);
          const RateRow& range = row_of(s, n);
          if (s.claims && single.verdict != Verdict::undecided) REQUIRE(range.verdict == single.verdict);
          if (range.scale == 0 && single.scale == 0) {
            REQUIRE(range.lhs.lo <= single.lhs.lo);
            REQUIRE(single.lhs.hi <= range.lhs.hi);
            REQUIRE(range.rhs.lo <= single.rhs.lo);
            REQUIRE(single.rhs.hi <= range.rhs.hi);
          }
        }
      }
    }
  }
}

TEST_CASE("add_rate_point: a verdict change or a gap closes a range, n <= 8 keep rows of their own") {
  RateSeries s;
  s.theorem = "thm3";
  const Quantity one = Quantity::point(1, 128), two = Quantity::point(2, 128), half = Quantity::point(Rational(1, 2), 128);
  for (std::uint64_t n = 7; n <= 20; ++n) add_rate_point(s, n, one, n < 15 ? two : half, {});
  add_rate_point(s, 22, one, two, {});
  add_rate_point(s, 23, one, two, {});
  close_rate_rows(s);
  REQUIRE(s.rows.size() == 5);
  CHECK((s.rows[0].n == 7 && s.rows[0].last == 7 && s.rows[1].n == 8 && s.rows[1].last == 8));
  CHECK((s.rows[2].n == 9 && s.rows[2].last == 14 && s.rows[2].verdict == Verdict::holds));
  CHECK((s.rows[3].n == 15 && s.rows[3].last == 20 && s.rows[3].verdict == Verdict::violated));
  CHECK((s.rows[4].n == 22 && s.rows[4].last == 23));
  CHECK((s.rows[2].rhs.lo == 2 && s.rows[2].rhs.hi == 2 && s.rows[3].rhs.hi == Rational(1, 2)));
  CHECK_THROWS_AS(add_rate_point(s, 23, one, two, {}), PreconditionError);  // n must increase
}

TEST_CASE("add_rate_point: a series of values closes its range before the hull passes 2^-8 of its size") {
  RateSeries s;
  s.theorem = "thm1";
  s.claims = false;
  for (std::uint64_t n = 9; n <= 600; ++n) {
    const Quantity v = Quantity::point(Rational(1000 + static_cast<long>(n), 1000), 128);  // grows by 0.1% per n
    add_rate_point(s, n, v, v, {});
  }
  close_rate_rows(s);
  REQUIRE(s.rows.size() > 2);
  for (const auto& r : s.rows) CHECK(r.lhs.hi - r.lhs.lo <= r.lhs.hi / 255);  // 2^-8, and the outward rounding
}

TEST_CASE("blocks: a verdict change inside a block is decided n by n, the rest a block at a time") {
  const unsigned p = 128;
  const RateContext k{p, Rational(1, 2), true, "1/2", Real(Rational(1, 2), p), Real(Rational(1), p)};
  RateSeries s;
  s.theorem = "test";
  // lhs 1/n against the bound 2/1999: violated up to n = 999, holds from n = 1000 on.
  const Quantity bound = Quantity::point(Rational(2, 1999), p);
  auto add = [&](const RatePoint& point) { add_rate_point(s, point, point.alpha, bound, {}); };
  std::uint64_t one_by_one = 0;
  RateBlocks blocks(
      k, {&s},
      [&](std::uint64_t n, const RateValues& v) {
        ++one_by_one;
        add(RatePoint{n, Quantity::of(v.alpha), Quantity::of(v.s), v.power_sum, Real(p), Quantity::of(v.alpha), v.power,
                      v.power, v.power});
      },
      add, 8);
  for (std::uint64_t n = 1; n <= 5000; ++n) {
    const Real inverse = Real(Rational(1), p) / Real(rational_from_u64(n), p);
    blocks.add(n, RateValues{inverse, inverse, Real(p), integer_power(n, k.c, p)});
  }
  blocks.flush();
  close_rate_rows(s);
  for (const RateRow& r : s.rows) UNSCOPED_INFO(r.n << ".." << r.last << " " << static_cast<int>(r.verdict));
  REQUIRE(s.rows.size() == 10);
  for (std::size_t i = 0; i < 8; ++i) CHECK(s.rows[i].verdict == Verdict::violated);
  CHECK((s.rows[8].n == 9 && s.rows[8].last == 999 && s.rows[8].verdict == Verdict::violated));
  CHECK((s.rows[9].n == 1000 && s.rows[9].last == 5000 && s.rows[9].verdict == Verdict::holds));
  CHECK(one_by_one < 1000);  // blocks decided most n; the one across n = 1000 was replayed
  CHECK(one_by_one > 8);
}

TEST_CASE("an undecided n is written only with its sides within the certificate's resolution") {
  // resolution 2^-(min(bits, 80) - 32) of the larger side: 2^-48 at 128 bits, 2^-21 at 53
  auto up_to = [](unsigned bits, unsigned long k) {  // [1, 1 + 2^-k]
    Real x(Rational(1), bits);
    x.join(Real(1 + 1 / Rational(Integer(1) << k), bits));
    return Quantity::of(x);
  };
  const Quantity one = Quantity::point(1, 128), one53 = Quantity::point(1, 53);
  CHECK_NOTHROW(expect_within_resolution(up_to(128, 60), one, "n = 9"));
  CHECK_THROWS_AS(expect_within_resolution(up_to(128, 40), one, "n = 9"), UsageError);
  CHECK_NOTHROW(expect_within_resolution(up_to(53, 30), one53, "n = 9"));
  CHECK_THROWS_WITH(expect_within_resolution(up_to(53, 20), one53, "n = 9"), Catch::Contains("rates at n = 9"));
}
