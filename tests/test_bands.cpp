// The 95% bands of experiment curves: Student-t quantiles against published values, the
// interval of a synthetic curve whose mean and variance are known, and its coverage.
#include <catch2/catch.hpp>

#include <cmath>

#include "ttql/sim/bands.hpp"
#include "ttql/sim/simulation.hpp"

using namespace ttql;

TEST_CASE("Student t quantiles match the published table") {
  // t_{0.975, df} (e.g. Abramowitz and Stegun, table 26.10).
  CHECK(student_t_975(1) == Approx(12.7062047).epsilon(1e-8));
  CHECK(student_t_975(2) == Approx(4.30265273).epsilon(1e-8));
  CHECK(student_t_975(9) == Approx(2.26215716).epsilon(1e-8));
  CHECK(student_t_975(30) == Approx(2.04227246).epsilon(1e-8));
  CHECK(student_t_975(99) == Approx(1.98421695).epsilon(1e-8));
  CHECK(student_t_975(100000) == Approx(1.95997).epsilon(1e-5));  // the normal 1.959964
  CHECK_THROWS_AS(student_t_975(0), std::invalid_argument);
}

TEST_CASE("the band of a synthetic curve with known sample variance") {
  // Ten units; at step n unit u has value n + (u - 4.5): mean n, sample variance
  // sum (u - 4.5)^2 / 9 = 82.5 / 9, so the half-width is t_{0.975,9} sqrt(82.5/9/10).
  StepStats stats(5);
  for (int u = 0; u < 10; ++u) {
    std::vector<double> curve;
    for (int n = 0; n < 5; ++n) curve.push_back(n + (u - 4.5));
    stats.add(curve);
  }
  REQUIRE(stats.units() == 10);
  const double half = 2.26215716 * std::sqrt(82.5 / 9 / 10);
  for (int n = 0; n < 5; ++n) {
    CHECK(stats.mean(n) == Approx(n).margin(1e-12));
    CHECK(stats.sd(n) == Approx(std::sqrt(82.5 / 9)).epsilon(1e-12));
    CHECK(stats.lo(n) == Approx(n - half).epsilon(1e-8).margin(1e-8));
    CHECK(stats.hi(n) == Approx(n + half).epsilon(1e-8));
  }
  CHECK_THROWS_AS(stats.add({1, 2}), std::invalid_argument);
  StepStats one(2);
  one.add({3, 4});
  CHECK(one.lo(1) == 4);  // one unit: no interval
  CHECK(one.hi(1) == 4);
}

TEST_CASE("the band covers a known mean about 95% of the time") {
  // 4000 synthetic curves of 8 normal units (Box-Muller from the project's seeded Rng) with
  // mean 2 and sd 3. The number covering is Binomial(4000, 0.95): sd 13.8; 5.5 sd either side
  // is [3724, 3876] (a correct interval fails this with probability below 1e-7).
  Rng rng(2024);
  int covered = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    StepStats s(1);
    for (int u = 0; u < 8; ++u) {
      const double z = std::sqrt(-2 * std::log(1 - rng.uniform())) * std::cos(2 * M_PI * rng.uniform());
      s.add({2 + 3 * z});
    }
    covered += s.lo(0) <= 2 && 2 <= s.hi(0);
  }
  CHECK(covered >= 3724);
  CHECK(covered <= 3876);
}
