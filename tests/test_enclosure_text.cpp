// EnclosureText against exact rational arithmetic: q_hat 2^scale -+ radius, printed by
// to_rational_string.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "test_support.hpp"
#include "ttql/documents/enclosure_text.hpp"

using namespace ttql;
using test::Q;

namespace {
std::string expected(double q_hat, long scale, const Rational& radius, bool upper) {
  Rational c(q_hat);
  if (scale > 0) mpq_mul_2exp(c.backend().data(), c.backend().data(), static_cast<mp_bitcnt_t>(scale));
  if (scale < 0) mpq_div_2exp(c.backend().data(), c.backend().data(), static_cast<mp_bitcnt_t>(-scale));
  return to_rational_string(upper ? Rational(c + radius) : Rational(c - radius));
}
std::string written(double q_hat, long scale, const Rational& radius, bool upper) {
  EnclosureText text(radius);
  std::string out = "x";
  text.append(out, q_hat, scale, upper);
  return out.substr(1);
}
}  // namespace

TEST_CASE("enclosure endpoints are written in lowest terms, exactly") {
  CHECK(written(0.5, 0, Q("1/4"), false) == "1/4");
  CHECK(written(0.5, 0, Q("1/4"), true) == "3/4");
  CHECK(written(0.75, 0, Q("1/4"), false) == "1/2");  // twos cancel beyond the radius's
  CHECK(written(3, 0, Q("1/3"), true) == "10/3");
  CHECK(written(-3, 2, Q("1/3"), false) == "-37/3");
  CHECK(written(0.25, 0, Q("1/4"), false) == "0");
  CHECK(written(2, 0, Q("2"), false) == "0");
  CHECK(written(0, 0, 0, true) == "0");
  CHECK(written(-0.0, 0, Q("5/6"), false) == "-5/6");
  CHECK(written(1e300, 0, 0, true) == expected(1e300, 0, 0, true));
  CHECK(written(0x1p-1074, 0, 0, true) == expected(0x1p-1074, 0, 0, true));  // subnormal

  const Rational radii[] = {0, Q("1/3"), Q("3/8"), Q("7/40"), Q("5"), Q("123456789012345678901/1208925819614629174706176"),
                            Q("1/6") * Q("1/1048576")};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    const double q_hat = (rng() % 2 ? 1 : -1) * std::ldexp(static_cast<double>(rng() >> 11), static_cast<int>(rng() % 140) - 100);
    const long scale = rng() % 4 == 0 ? static_cast<long>(rng() % 2000) - 1000 : 0;
    const Rational& radius = radii[rng() % std::size(radii)];
    const bool upper = rng() % 2;
    INFO(q_hat << " 2^" << scale << (upper ? " + " : " - ") << to_rational_string(radius));
    REQUIRE(written(q_hat, scale, radius, upper) == expected(q_hat, scale, radius, upper));
  }
}
