#include <catch2/catch.hpp>

#include "ttql/core/errors.hpp"
#include "ttql/core/rational.hpp"

using ttql::parse_rational;
using ttql::Rational;

static Rational parsed(const char* text) {
  std::string why;
  auto q = parse_rational(text, why);
  INFO(text << ": " << why);
  REQUIRE(q.has_value());
  return *q;
}

static std::string rejection(const char* text) {
  std::string why;
  auto q = parse_rational(text, why);
  REQUIRE_FALSE(q.has_value());
  return why;
}

TEST_CASE("decimal text is read exactly and never through a double") {
  CHECK(parsed("0.1") == Rational(1, 10));
  CHECK(parsed("-2.5e-3") == Rational(-1, 400));
  CHECK(parsed("2.5E+3") == 2500);
  CHECK(parsed("7") == 7);
  CHECK(parsed("0.30000000000000000000000000001") == Rational("30000000000000000000000000001/100000000000000000000000000000"));
  // 1e-400 underflows a double to 0; here it stays 10^-400.
  Rational tiny = parsed("1e-400");
  CHECK(tiny > 0);
  CHECK(tiny * parsed("1e400") == 1);
  CHECK(parsed("12345678901234567890123") == Rational("12345678901234567890123"));
}

TEST_CASE("fractions P/Q are read exactly and in lowest terms") {
  CHECK(parsed("1/3") == Rational(1, 3));
  CHECK(parsed("-6/4") == Rational(-3, 2));
  CHECK(ttql::to_rational_string(parsed("6/4")) == "3/2");
}

TEST_CASE("non-rational text is rejected with a reason") {
  CHECK(rejection("1/0") == "zero denominator");
  CHECK_FALSE(rejection("NaN").empty());
  CHECK_FALSE(rejection("Infinity").empty());
  CHECK_FALSE(rejection("inf").empty());
  CHECK_FALSE(rejection("").empty());
  CHECK_FALSE(rejection("1/-3").empty());
  CHECK_FALSE(rejection(" 1").empty());
  CHECK_FALSE(rejection("1.").empty());
  CHECK_FALSE(rejection(".5").empty());
  CHECK_FALSE(rejection("0x10").empty());
  CHECK_FALSE(rejection("1e").empty());
  CHECK(rejection("0.01E-99999999999999999999").find("exponent") != std::string::npos);
  CHECK(rejection("1e10001").find("exponent") != std::string::npos);
}

TEST_CASE("round_to_decimal respects its direction") {
  const Rational third(1, 3);
  Rational lo = ttql::round_to_decimal(third, 5, ttql::Rounding::down);
  Rational hi = ttql::round_to_decimal(third, 5, ttql::Rounding::up);
  CHECK(lo <= third);
  CHECK(hi >= third);
  CHECK(hi - lo <= Rational(1, 10000));
  CHECK(ttql::round_to_decimal(Rational(-1, 3), 3, ttql::Rounding::down) < Rational(-1, 3));
  CHECK(ttql::round_to_decimal(Rational(5, 4), 2, ttql::Rounding::nearest) == Rational(13, 10));
  CHECK(ttql::round_to_decimal(Rational(0), 3, ttql::Rounding::up) == 0);
}

TEST_CASE("to_decimal_string prints decimal rationals exactly") {
  CHECK(ttql::to_decimal_string(Rational(-99, 8)) == "-12.375");
  CHECK(ttql::to_decimal_string(Rational(1, 1000)) == "0.001");
  CHECK(ttql::to_decimal_string(Rational(42)) == "42");
  CHECK_THROWS_AS(ttql::to_decimal_string(Rational(1, 3)), ttql::PreconditionError);
}

// Boost's string constructor reads a leading 0 as octal and 0x as hex; input text must not.
TEST_CASE("leading zeros are decimal, never octal or hex") {
  CHECK(ttql::decimal_integer("010") == 10);
  CHECK(ttql::decimal_integer("0009") == 9);
  CHECK(parsed("010") == Rational(10));
  CHECK(parsed("007/010") == Rational(7, 10));
  CHECK(parsed("0.010") == Rational(1, 100));
  CHECK(parsed("-010e0") == Rational(-10));
  std::string why;
  CHECK_FALSE(parse_rational("0x10", why));
  CHECK_THROWS_AS(ttql::decimal_integer("0x10"), ttql::PreconditionError);
  CHECK_THROWS_AS(ttql::decimal_integer(""), ttql::PreconditionError);
}

TEST_CASE("P/Q text comes back in lowest terms with a positive denominator") {
  const Rational q = parsed("-6/4");
  CHECK(ttql::to_rational_string(q) == "-3/2");
  CHECK(ttql::to_rational_string(parsed("0")) == "0");
  CHECK(ttql::to_rational_string(parsed("-7")) == "-7");
  CHECK(ttql::to_rational_string(parsed("-999/1000")) == "-999/1000");
  const std::string big = "1" + std::string(400, '0') + "/3";  // no rounding of the text's length
  CHECK(ttql::to_rational_string(parsed(big.c_str())) == big);
  const std::string tiny = "1/1" + std::string(300, '0');
  CHECK(ttql::to_rational_string(parsed(tiny.c_str())) == tiny);
  CHECK(numerator(q) == -3);
  CHECK(denominator(q) == 2);
  CHECK(parsed("10/20") == Rational(1, 2));
}

TEST_CASE("a rational in a message is cut to an excerpt with its length") {
  CHECK(ttql::rational_excerpt(Rational(1, 3)) == "1/3");
  ttql::Integer big;
  mpz_ui_pow_ui(big.backend().data(), 10, 100);
  const Rational sum = Rational(1) + Rational(1) / Rational(big);  // 101 + 1 + 101 characters
  CHECK(ttql::rational_excerpt(sum) == ttql::to_rational_string(sum).substr(0, 60) + "... (203 characters)");
  CHECK(ttql::rational_excerpt(sum, 1000) == ttql::to_rational_string(sum));
}
