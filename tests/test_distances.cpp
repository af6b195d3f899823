// The fast paths of the pair's distances against brute force in exact rationals: the
// supremum distance of two enclosure-mode Q* certificates (found in doubles, then exactly)
// and the transition distances (rows filtered in doubles, the candidates exact).
#include <catch2/catch.hpp>

#include <random>

#include "test_support.hpp"
#include "ttql/results/delta.hpp"
#include "ttql/results/prop1.hpp"

using namespace ttql;
using test::Q;

namespace {

CubeMdp dyadic(std::vector<double> q_hat, const Rational& radius, long scale = 0) {
  CubeMdp m;
  m.cert.method = "enclose";
  m.cert.q_hat_dyadic = std::move(q_hat);
  m.cert.q_hat_scale = scale;
  m.cert.radius = radius;
  return m;
}

// sup_i |x_i - y_i| over the enclosures, by the textbook interval rules, and the first i
// where the upper end is largest.
SupDistance brute_sup_distance(const CubeMdp& a, const CubeMdp& b) {
  SupDistance d{RatInterval::point(0), 0};
  for (std::size_t i = 0; i < a.cert.size(); ++i) {
    const RatInterval x = a.cert.enclosure(i), y = b.cert.enclosure(i);
    const Rational lo = std::max({Rational(0), Rational(x.lo - y.hi), Rational(y.lo - x.hi)});
    const Rational hi = std::max(Rational(x.hi - y.lo), Rational(y.hi - x.lo));
    if (hi > d.value.hi) d.argmax = i;
    d.value.lo = std::max(d.value.lo, lo), d.value.hi = std::max(d.value.hi, hi);
  }
  return d;
}

void same(const SupDistance& x, const SupDistance& y) {
  CHECK(x.value.lo == y.value.lo);
  CHECK(x.value.hi == y.value.hi);
  CHECK(x.argmax == y.argmax);
}

}  // namespace

TEST_CASE("the supremum distance of dyadic enclosures is the exact one, ties included") {
  // every rounded |D| is 1: the exact maximum 1 - 2^-60 is at index 1
  const CubeMdp a = dyadic({1, 1, 1}, Q("1/3")), b = dyadic({0x1p-60 * 3, 0x1p-60, 0x1p-60 * 2}, Q("1/7"));
  const SupDistance d = sup_distance(a, b);
  CHECK(d.argmax == 1);
  CHECK(d.value.hi == Rational(1) - Rational(0x1p-60) + Q("10/21"));
  CHECK(d.value.lo == Rational(1) - Rational(0x1p-60) - Q("10/21"));
  same(d, brute_sup_distance(a, b));
  // overlapping enclosures: lo is 0; a scale of 2^-3 applies to both
  const CubeMdp c = dyadic({1, 2}, Q("1"), -3), e = dyadic({1.5, 2}, Q("1/2"), -3);
  same(sup_distance(c, e), brute_sup_distance(c, e));
  CHECK(sup_distance(c, e).value.lo == 0);
  CHECK(sup_distance(c, e).value.hi == Q("1/16") + Q("3/2"));
  // equal centres and zero radii: exactly 0 at index 0
  const CubeMdp z = dyadic({5, -5}, 0);
  same(sup_distance(z, dyadic({5, -5}, 0)), SupDistance{RatInterval::point(0), 0});
  // huge opposite values: the rounded difference overflows, the exact one does not
  const CubeMdp h = dyadic({1e308, -1e308, 1.7e308}, 0), k = dyadic({-1e308, 1e308, -1.7e308}, 0);
  same(sup_distance(h, k), brute_sup_distance(h, k));
  CHECK(sup_distance(h, k).argmax == 2);

  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> x(40), y(40);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double base = static_cast<double>(rng() % 5);  // many equal differences
      x[i] = base + std::ldexp(static_cast<double>(rng() % 8), -52 - static_cast<int>(rng() % 4));
      y[i] = (rng() % 2 ? 1.0 : -1.0) * std::ldexp(static_cast<double>(rng() % 8), -50);
    }
    const long scale = static_cast<long>(rng() % 5) - 2;
    const CubeMdp p = dyadic(x, Rational(static_cast<unsigned long>(rng() % 4), 7), scale),
                  q = dyadic(y, Rational(static_cast<unsigned long>(rng() % 4), 11), scale);
    INFO("trial " << trial);
    same(sup_distance(p, q), brute_sup_distance(p, q));
  }
}

TEST_CASE("the transition distances filtered in doubles are the exact maxima") {
  // rows that differ by less than doubles resolve: the exact maxima are rows 2 and 1
  const Rational e = Rational(1) / Q("1000000000000000000000000");  // 10^-24
  Mdp a = test::make_mdp(3, 1, 0, {0, 0, 0},
                         {{{0, Q("1/2")}, {1, Q("1/2")}}, {{0, Q("1/2") + e}, {1, Q("1/2") - e}}, {{0, Q("1/2") + 2 * e}, {1, Q("1/2") - 2 * e}}});
  Mdp b = test::make_mdp(3, 1, 0, {0, 0, 0}, {{{0, Q("1/4")}, {1, Q("3/4")}}, {{0, Q("1/4")}, {1, Q("3/4")}}, {{0, Q("1/4")}, {1, Q("3/4")}}});
  CHECK(transition_distance(a, b, PNorm::induced) == Q("1/2") + 4 * e);
  CHECK(transition_distance(a, b, PNorm::entrywise) == Q("1/4") + 2 * e);
  a.rows = b.rows;  // shared rows: 0 without a pass
  CHECK(transition_distance(a, b, PNorm::induced) == 0);

  // Rows whose order in doubles is the reverse of the exact one. Row 0: (1/2, 1/2) against
  // (1/2 + e, 1/2 - e), e = 2^-54 + 2^-60: exactly 2e, about 1.13e-16, but 3 * 2^-54 (1.67e-16)
  // in doubles, both entries rounding away. Row 1: uniform 1/7 against the same with d = 11/2^57
  // moved from entry 0 to entry 4: exactly 2d, about 1.53e-16, but 1.39e-16 in doubles. The
  // larger exact row is the smaller in doubles, so a filter without its error margin keeps
  // only row 0 and answers 2e.
  {
    const Rational half = Q("1/2"), e = Q("1/18014398509481984") + Q("1/1152921504606846976"), d = Q("11/144115188075855872");
    std::vector<std::pair<std::size_t, Rational>> uniform, moved;
    for (std::size_t j = 0; j < 7; ++j) uniform.emplace_back(j, Q("1/7"));
    moved = uniform;
    moved[0].second -= d, moved[4].second += d;
    const Mdp x = test::make_mdp(7, 1, 0, std::vector<Rational>(7, 0), {{{0, half}, {1, half}}, uniform, uniform, uniform, uniform, uniform, uniform});
    const Mdp y = test::make_mdp(7, 1, 0, std::vector<Rational>(7, 0), {{{0, half + e}, {1, half - e}}, moved, uniform, uniform, uniform, uniform, uniform});
    REQUIRE(2 * d > 2 * e);
    CHECK(transition_distance(x, y, PNorm::induced) == 2 * d);
    CHECK(transition_distance(x, y, PNorm::entrywise) == d);
  }

  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 100; ++trial) {
    const std::size_t S = 6;
    auto random_rows = [&] {
      std::vector<std::vector<std::pair<std::size_t, Rational>>> rows;
      for (std::size_t i = 0; i < S; ++i) {
        const unsigned long d = 1 + rng() % 3;  // few denominators: many equal distances
        const unsigned long n = rng() % (d + 1);
        std::vector<std::pair<std::size_t, Rational>> row;
        if (n > 0) row.emplace_back(i, Rational(n, d));
        if (n < d) row.emplace_back((i + 1 + rng() % (S - 1)) % S, Rational(d - n, d));
        std::sort(row.begin(), row.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        rows.push_back(row);
      }
      return rows;
    };
    const Mdp x = test::make_mdp(S, 1, 0, std::vector<Rational>(S, 0), random_rows()),
              y = test::make_mdp(S, 1, 0, std::vector<Rational>(S, 0), random_rows());
    for (PNorm norm : {PNorm::induced, PNorm::entrywise}) {
      Rational brute = 0;
      for (std::size_t i = 0; i < S; ++i) {
        std::vector<Rational> dx(S, 0), dy(S, 0);
        for (const auto& t : x.rows[i]) dx[t.next] += t.probability.value();
        for (const auto& t : y.rows[i]) dy[t.next] += t.probability.value();
        Rational row = 0;
        for (std::size_t j = 0; j < S; ++j)
          row = norm == PNorm::induced ? Rational(row + abs_q(dx[j] - dy[j])) : std::max(row, abs_q(dx[j] - dy[j]));
        brute = std::max(brute, row);
      }
      INFO("trial " << trial << " norm " << pnorm_name(norm));
      CHECK(transition_distance(x, y, norm) == brute);
    }
  }
}
