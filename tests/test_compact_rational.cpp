// CompactRational, the 16-byte probability: small exactly when the lowest terms fit 64-bit
// words, equal to the GMP value it stands for, and read so by the one-pass reader.
#include <catch2/catch.hpp>

#include <random>

#include "ttql/core/compact_rational.hpp"
#include "ttql/core/rounding.hpp"
#include "ttql/mdp/pair_reader.hpp"

using namespace ttql;

namespace {
Rational q(const char* text) {
  std::string why;
  return *parse_rational(text, why);
}
CompactRational from_text(const char* text) {
  ShortDecimal d;
  REQUIRE(parse_short_decimal(text, d));
  return CompactRational::from_short_decimal(d);
}
}  // namespace

TEST_CASE("a compact rational is small iff its lowest terms fit 64-bit words") {
  CHECK(from_text("0.125").is_small());
  CHECK(from_text("0.125").small_numerator() == 1);
  CHECK(from_text("0.125").small_denominator() == 8);
  CHECK(from_text("0.10") == CompactRational(Rational(1, 10)));
  CHECK(from_text("0.10").small_denominator() == 10);
  CHECK(from_text("1e19").is_small());                        // 10^19 < 2^64
  CHECK(from_text("1e19").value() == q("10000000000000000000"));
  CHECK_FALSE(from_text("2e19").is_small());                  // 2 10^19 > 2^64
  CHECK(from_text("2e19").value() == q("20000000000000000000"));
  CHECK(from_text("-0").is_small());
  CHECK(from_text("-0").sign() == 0);
  CHECK(from_text("-0") == CompactRational());
  CHECK_FALSE(from_text("-0.5").is_small());                  // negative: held as a Rational
  CHECK(from_text("-0.5").sign() == -1);
  CHECK(from_text("-0.5").value() == Rational(-1, 2));
  CHECK(CompactRational::from_words(6, 4).small_numerator() == 3);
  CHECK(CompactRational::from_words(6, 4).small_denominator() == 2);
  CHECK(CompactRational::from_words(0, 7) == CompactRational());

  const Rational two_64 = q("18446744073709551616");
  CHECK_FALSE(CompactRational(Rational(1) / two_64).is_small());     // denominator 2^64
  CHECK(CompactRational(Rational(1) / (two_64 - 1)).is_small());     // 2^64 - 1 fits
  CHECK(CompactRational((two_64 - 1) / 3).is_small());               // an integer in lowest terms
  CHECK(CompactRational(-3).value() == -3);
  CHECK(CompactRational(7u).value() == 7);
}

TEST_CASE("a compact rational built from an unreduced GMP value is still canonical") {
  Rational half;  // 2/4 written into GMP directly, as "P/Q" text gives it
  mpz_set_ui(mpq_numref(half.backend().data()), 2);
  mpz_set_ui(mpq_denref(half.backend().data()), 4);
  CHECK(CompactRational(half) == CompactRational(Rational(1, 2)));
  Rational big_half;  // (2^70) / (2^71): reduces to 1/2, small
  mpz_ui_pow_ui(mpq_numref(big_half.backend().data()), 2, 70);
  mpz_ui_pow_ui(mpq_denref(big_half.backend().data()), 2, 71);
  const CompactRational x(big_half);
  CHECK(x.is_small());
  CHECK(x == CompactRational(Rational(1, 2)));
}

TEST_CASE("a compact rational's value, copies and moves agree with GMP's") {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 5000; ++i) {
    Integer n(static_cast<unsigned long>(rng())), d(static_cast<unsigned long>(rng() | 1));
    if (i % 3 == 0) n *= Integer(static_cast<unsigned long>(rng()));  // often beyond 64 bits
    if (i % 5 == 0) n = -n;
    const Rational exact(n, d);
    const CompactRational x(exact);
    INFO(to_rational_string(exact));
    CHECK(x.value() == exact);
    CHECK(x.sign() == sign(exact));
    CHECK(x.is_small() == (exact >= 0 && numerator(exact) < Integer("18446744073709551616") &&
                           denominator(exact) < Integer("18446744073709551616")));
    CompactRational copy = x;
    CHECK(copy == x);
    CompactRational moved = std::move(copy);
    CHECK(moved.value() == exact);
    CHECK(copy == CompactRational());  // moved-from: zero
    copy = moved;
    CHECK(copy == moved);
    copy = CompactRational(Rational(1, 3));
    CHECK(moved.value() == exact);  // deep copies: changing one leaves the other
  }
}

TEST_CASE("a compact rational's doubles are the correctly rounded ones") {
  double n, d;
  CHECK(exact_double_parts(CompactRational(Rational(3, 8)), n, d));
  CHECK((n == 3 && d == 8));
  CHECK_FALSE(exact_double_parts(CompactRational::from_words((std::uint64_t{1} << 53) + 1, 2), n, d));
  CHECK(denominator_is_power_of_two(CompactRational(Rational(3, 8))));
  CHECK_FALSE(denominator_is_power_of_two(CompactRational(Rational(1, 10))));
  CHECK(to_double_nearest(CompactRational(Rational(1, 10))) == 0.1);  // the literal is the nearest double
  {
    const UpwardRoundingScope up;  // nearest even under another rounding mode
    CHECK(to_double_nearest(CompactRational(Rational(1, 3))) == to_double_nearest(Rational(1, 3)));
    CHECK(to_double_nearest(CompactRational(Rational(1, 3))) < to_double_up(Rational(1, 3)));
  }
  const Rational tiny = Rational(1) / q("18446744073709551616");  // big form: the MPFR path
  CHECK(to_double_nearest(CompactRational(tiny)) == 0x1p-64);
}

TEST_CASE("the one-pass reader holds short-decimal probabilities small and others exactly") {
  const MdpPair p = read_mdp_pair(R"({"source": {"gamma": 0.5, "reward": [[0], [0]],
        "transition": [[{"0": "1/36893488147419103232", "1": "36893488147419103231/36893488147419103232"}],
                       [[0.25, 0.75]]]},
      "target": {"gamma": 0.5, "reward": [[0], [0]], "transition": [[[0.5, 0.5]], [{"1": 1.000}]]}})",
                                  ParseOptions{false, "x"});
  REQUIRE(p.source.rows[0].size() == 2);
  CHECK_FALSE(p.source.rows[0][0].probability.is_small());  // 2^-65
  CHECK(p.source.rows[0][0].probability.value() == Rational(1) / q("36893488147419103232"));
  CHECK(p.source.rows[0][1].probability.value() == q("36893488147419103231/36893488147419103232"));
  CHECK(p.source.rows[1][0].probability.is_small());
  CHECK(p.source.rows[1][1].probability == CompactRational(Rational(3, 4)));
  CHECK(p.target.rows[1][0].probability == CompactRational(1));
}
