#include "ttql/results/holm.hpp"

#include <algorithm>
#include <numeric>

#include "ttql/core/errors.hpp"

namespace ttql {

std::vector<bool> holm_rejects(const std::vector<Rational>& p, const Rational& alpha) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<bool> rejected(p.size(), false);
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (p[order[i]] > alpha / rational_from_u64(p.size() - i)) break;
    rejected[order[i]] = true;
  }
  return rejected;
}

Rational p_value_floor() {
  mpz_class ten60;
  mpz_ui_pow_ui(ten60.get_mpz_t(), 10, 60);
  return Rational(mpz_class(1), ten60);
}

RatInterval p_value_bracket(const Rational& p) {
  TTQL_EXPECT(p >= 0 && p <= 1, "a p-value lies in [0, 1]");
  if (p == 1) return RatInterval{1, 1};
  const Rational floor_value = p_value_floor();
  if (p < floor_value) return RatInterval{0, floor_value};
  // scale = 10^(15 - e) with 10^e <= p < 10^(e+1): p * scale has 16 digits before the point.
  Rational scale = 1;
  while (p * scale < Rational(mpz_class("1000000000000000"))) scale *= 10;
  const Rational scaled = p * scale;
  mpz_class down = scaled.get_num() / scaled.get_den();  // floor, scaled > 0
  mpz_class up = down + 1;
  if (Rational(down) == scaled) down -= 1;  // strictly outward
  RatInterval r{Rational(down) / scale, Rational(up) / scale};
  r.lo.canonicalize();
  r.hi.canonicalize();
  return r;
}

}  // namespace ttql
