#include <catch2/catch.hpp>

#include "ttql/core/errors.hpp"
#include "ttql/core/rational.hpp"

using ttql::parse_rational;

static mpq_class parsed(const char* text) {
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
  CHECK(parsed("0.1") == mpq_class(1, 10));
  CHECK(parsed("-2.5e-3") == mpq_class(-1, 400));
  CHECK(parsed("2.5E+3") == 2500);
  CHECK(parsed("7") == 7);
  CHECK(parsed("0.30000000000000000000000000001") == mpq_class("30000000000000000000000000001/100000000000000000000000000000"));
  // 1e-400 underflows a double to 0; here it stays 10^-400.
  mpq_class tiny = parsed("1e-400");
  CHECK(tiny > 0);
  CHECK(tiny * parsed("1e400") == 1);
  CHECK(parsed("12345678901234567890123") == mpq_class("12345678901234567890123"));
}

TEST_CASE("fractions P/Q are read exactly and in lowest terms") {
  CHECK(parsed("1/3") == mpq_class(1, 3));
  CHECK(parsed("-6/4") == mpq_class(-3, 2));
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
  const mpq_class third(1, 3);
  mpq_class lo = ttql::round_to_decimal(third, 5, ttql::Rounding::down);
  mpq_class hi = ttql::round_to_decimal(third, 5, ttql::Rounding::up);
  CHECK(lo <= third);
  CHECK(hi >= third);
  CHECK(hi - lo <= mpq_class(1, 10000));
  CHECK(ttql::round_to_decimal(mpq_class(-1, 3), 3, ttql::Rounding::down) < mpq_class(-1, 3));
  CHECK(ttql::round_to_decimal(mpq_class(5, 4), 2, ttql::Rounding::nearest) == mpq_class(13, 10));
  CHECK(ttql::round_to_decimal(mpq_class(0), 3, ttql::Rounding::up) == 0);
}

TEST_CASE("to_decimal_string prints decimal rationals exactly") {
  CHECK(ttql::to_decimal_string(mpq_class(-99, 8)) == "-12.375");
  CHECK(ttql::to_decimal_string(mpq_class(1, 1000)) == "0.001");
  CHECK(ttql::to_decimal_string(mpq_class(42)) == "42");
  CHECK_THROWS_AS(ttql::to_decimal_string(mpq_class(1, 3)), ttql::PreconditionError);
}
