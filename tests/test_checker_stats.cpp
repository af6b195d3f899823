// The checker's own Holm procedure (checker/src/audit_stats.cpp) against hand-worked
// families, independent of the producer's results/holm.cpp.
#include <catch2/catch.hpp>

#include "audit_stats.hpp"

using chk::HolmTest;
using chk::Tail;

namespace {
// Tests whose enclosures are the exact p-values given (m, k unused away from a threshold).
std::vector<HolmTest> exact(std::initializer_list<const char*> p) {
  std::vector<HolmTest> out;
  for (const char* text : p) out.push_back(HolmTest{10, 1, Tail{mpq_class(text), mpq_class(text)}, "/rows"});
  for (auto& t : out) t.tail.lo.canonicalize(), t.tail.hi.canonicalize();
  return out;
}
}  // namespace

TEST_CASE("checker: Holm's step-down on hand-worked families", "[stats]") {
  chk::TailOracle oracle(8);
  const mpq_class alpha(1, 20), half(1, 2);
  // 12/1000 <= 1/80, 13/1000 <= 1/60, 20/1000 <= 1/40, 1/2 > 1/20: three rejected.
  CHECK(chk::holm(exact({"13/1000", "1/2", "12/1000", "20/1000"}), half, alpha, oracle) ==
        std::vector<bool>{true, false, true, true});
  // The stop at the first failure: 40/1000 > 1/40 keeps 49/1000 although it is <= 1/20.
  CHECK(chk::holm(exact({"40/1000", "1/1000", "49/1000"}), half, alpha, oracle) == std::vector<bool>{false, true, false});
  // A wide enclosure at a threshold: [1/20, 1/10] holds P(X >= 4) = 1/16 of Bin(4, 1/2); at
  // rank 2 (threshold 1/20) only the exact tail decides, and 1/16 > 1/20 stops Holm at r = 1.
  std::vector<HolmTest> wide = exact({"2/100", "1/20"});
  wide[1].tail.hi = mpq_class(1, 10);
  wide[1].m = 4, wide[1].k = 4;
  CHECK(chk::holm(wide, half, alpha, oracle) == std::vector<bool>{true, false});
}

TEST_CASE("checker: binomial tails enclose the exact values", "[stats]") {
  chk::TailOracle oracle(8);
  const mpq_class half(1, 2);
  const Tail t = oracle.tail(4, 2, half, "/rows");  // 11/16
  CHECK(t.lo <= mpq_class(11, 16));
  CHECK(t.hi >= mpq_class(11, 16));
  CHECK(oracle.sign(4, 2, half, mpq_class(2, 3), "/rows") > 0);
  CHECK(oracle.sign(4, 2, half, mpq_class(7, 10), "/rows") < 0);
  CHECK(oracle.sign(4, 0, half, mpq_class(1), "/rows") == 0);  // exactly 1
}

TEST_CASE("checker: tails of 10^5 runs, near 1 or near 0, are enclosed and decided", "[stats]") {
  chk::TailOracle oracle(0);  // no retries: each decision from the first enclosure or the (0, 1) bounds
  const mpq_class half(1, 2), twentieth(1, 20);
  // P(X >= 818), X ~ Bin(10^5, 1/2): 1 - 10^-(about 27000). Its p-value bracket ends at 1.
  const Tail near_one = oracle.tail(100000, 818, half, "/rows");
  CHECK(near_one.hi == 1);
  CHECK(oracle.sign(near_one, 100000, 818, half, mpq_class(1), "/rows") == -1);
  CHECK(oracle.sign(near_one, 100000, 818, half, mpq_class(99999, 100000), "/rows") == 1);
  // Above the mode, at delta = 1/20: P(X >= 6000) of Bin(10^5, 1/20) is below 10^-20, above 0.
  const Tail far = oracle.tail(100000, 6000, twentieth, "/rows");
  CHECK(far.lo > 0);
  CHECK(far.hi < mpq_class(1, mpz_class("100000000000000000000")));
  CHECK(oracle.sign(far, 100000, 6000, twentieth, mpq_class(0), "/rows") == 1);
  // Below the mode: P(X >= 4000) is within 10^-6 of 1.
  const Tail below = oracle.tail(100000, 4000, twentieth, "/rows");
  CHECK(below.lo > mpq_class(999999, 1000000));
}
