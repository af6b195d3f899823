#include "ttql/solve/reference_residual.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "ttql/core/errors.hpp"

namespace ttql {
namespace {

// lcm(a, b) into `out`; false if it exceeds 64 bits.
bool lcm_fits(std::uint64_t a, std::uint64_t b, std::uint64_t& out) {
  return !__builtin_mul_overflow(a / std::gcd(a, b), b, &out);
}

// out := x, exactly.
void set_int128(mpz_ptr out, __int128 x) {
  const bool negative = x < 0;
  const unsigned __int128 magnitude = negative ? -static_cast<unsigned __int128>(x) : static_cast<unsigned __int128>(x);
  mpz_set_ui(out, static_cast<std::uint64_t>(magnitude >> 64));
  mpz_mul_2exp(out, out, 64);
  mpz_add_ui(out, out, static_cast<std::uint64_t>(magnitude));
  if (negative) mpz_neg(out, out);
}

// Row i over one 64-bit common denominator, appended to num; false if some part exceeds 64 bits.
template <class Row>
bool scale_row_64(const Row& row, std::uint64_t& den, std::vector<std::uint64_t>& num) {
  den = 1;
  for (const auto& t : row)
    if (!t.probability.is_small() || !lcm_fits(den, t.probability.small_denominator(), den)) return false;
  for (const auto& t : row) {
    std::uint64_t scaled = 0;
    if (__builtin_mul_overflow(t.probability.small_numerator(), den / t.probability.small_denominator(), &scaled))
      return false;
    num.push_back(scaled);
  }
  return true;
}

}  // namespace

ExactResidualRows::ExactResidualRows(const Mdp& m) : m_(m) {
  TTQL_EXPECT(m.states <= std::numeric_limits<std::uint32_t>::max(), "state indices fit 32 bits");
  den_.resize(m.pairs());
  narrow_.assign(m.pairs(), 0);
  big_slot_.assign(m.pairs(), 0);
  num_.reserve(m.nonzeros());
  next_.reserve(m.nonzeros());
  row_start_.reserve(m.pairs() + 1);
  for (std::size_t i = 0; i < m.pairs(); ++i) {
    row_start_.push_back(next_.size());
    for (const auto& t : m.rows[i]) next_.push_back(static_cast<std::uint32_t>(t.next));
    if (scale_row_64(m.rows[i], den_[i], num_)) {
      narrow_[i] = std::all_of(num_.begin() + static_cast<std::ptrdiff_t>(row_start_[i]), num_.end(),
                               [](std::uint64_t n) { return n < (std::uint64_t{1} << 32); });
      continue;
    }
    num_.resize(next_.size());  // placeholders keep num_ aligned with next_
    den_[i] = 0;
    big_slot_[i] = big_.size();
    BigRow& big = big_.emplace_back();
    big.den = 1;
    std::vector<Rational> p;
    for (const auto& t : m.rows[i]) {
      p.push_back(t.probability.value());
      mpz_lcm(big.den.backend().data(), big.den.backend().data(), mpq_denref(p.back().backend().data()));
    }
    for (const Rational& x : p) {
      Integer& n = big.num.emplace_back();
      mpz_divexact(n.backend().data(), big.den.backend().data(), mpq_denref(x.backend().data()));
      mpz_mul(n.backend().data(), n.backend().data(), mpq_numref(x.backend().data()));
    }
  }
  row_start_.push_back(next_.size());
}

ResidualRange ExactResidualRows::residual_range(const std::vector<Rational>& q) const {
  if (q.size() != m_.pairs()) throw std::logic_error("residual_range: one value per (s, a)");
  // q = qint / 2^shift with integers qint, one common power of two; in 64-bit integers
  // (small) when every |qint| < 2^62, else in GMP integers.
  mp_bitcnt_t shift = 0;
  for (const Rational& x : q) {
    mpz_srcptr d = mpq_denref(x.backend().data());
    if (mpz_popcount(d) != 1) throw std::logic_error("residual_range: an iterate entry is not dyadic");
    shift = std::max(shift, mpz_scan1(d, 0));
  }
  auto lift = [&](std::size_t i) { return shift - mpz_scan1(mpq_denref(q[i].backend().data()), 0); };
  const bool small = std::all_of(q.begin(), q.end(), [&](const Rational& x) {
    return mpz_sizeinbase(mpq_numref(x.backend().data()), 2) + lift(&x - q.data()) <= 62;
  });
  std::vector<std::int64_t> qs(small ? q.size() : 0);
  std::vector<Integer> qint(small ? 0 : q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (small) qs[i] = mpz_get_si(mpq_numref(q[i].backend().data())) * (std::int64_t{1} << lift(i));
    else mpz_mul_2exp(qint[i].backend().data(), mpq_numref(q[i].backend().data()), lift(i));
  }
  auto load = [&](std::size_t i, mpz_ptr out) { small ? mpz_set_si(out, qs[i]) : mpz_set(out, qint[i].backend().data()); };
  auto greater = [&](std::size_t i, std::size_t j) {
    return small ? qs[i] > qs[j] : mpz_cmp(qint[i].backend().data(), qint[j].backend().data()) > 0;
  };
  // v(s) = max_a q(s, a), as the index of a maximising entry (one scale: integer order is the order)
  std::vector<std::size_t> best(m_.states);
  for (std::size_t s = 0; s < m_.states; ++s) {
    best[s] = s * m_.actions;
    for (std::size_t a = 1; a < m_.actions; ++a)
      if (greater(s * m_.actions + a, best[s])) best[s] = s * m_.actions + a;
  }
  std::vector<std::int64_t> vs(small ? m_.states : 0);
  for (std::size_t s = 0; s < vs.size(); ++s) vs[s] = qs[best[s]];
  mpz_srcptr gn = mpq_numref(m_.gamma.backend().data()), gd = mpq_denref(m_.gamma.backend().data());
  // (T q - q)(i) = N / (D gd 2^shift) with D = rd den and
  // N = gd den (rn 2^shift - qint rd) + rd gn dot, dot = sum num * v(next) (den, num of the row).
  Integer dot, den, n, d, low_n, low_d, high_n, high_d, t, u;
  auto z = [](Integer& x) { return x.backend().data(); };
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (small && narrow_[i]) {
      __int128 sum = 0;
      for (std::size_t k = row_start_[i]; k < row_start_[i + 1]; ++k) sum += static_cast<__int128>(num_[k]) * vs[next_[k]];
      set_int128(z(dot), sum);
    } else {
      mpz_set_ui(z(dot), 0);
      for (std::size_t k = row_start_[i]; k < row_start_[i + 1]; ++k) {
        load(best[next_[k]], z(t));
        if (den_[i] != 0) mpz_addmul_ui(z(dot), z(t), num_[k]);
        else mpz_addmul(z(dot), z(t), big_[big_slot_[i]].num[k - row_start_[i]].backend().data());
      }
    }
    if (den_[i] != 0) mpz_set_ui(z(den), den_[i]);
    else mpz_set(z(den), big_[big_slot_[i]].den.backend().data());
    mpz_srcptr rn = mpq_numref(m_.reward[i].backend().data()), rd = mpq_denref(m_.reward[i].backend().data());
    mpz_mul_2exp(z(n), rn, shift);
    load(i, z(t));
    mpz_submul(z(n), z(t), rd);
    mpz_mul(z(n), z(n), gd);
    mpz_mul(z(n), z(n), z(den));
    mpz_mul(z(u), gn, z(dot));
    mpz_addmul(z(n), rd, z(u));
    mpz_mul(z(d), rd, z(den));
    if (i == 0) {
      mpz_set(z(low_n), z(n)), mpz_set(z(low_d), z(d)), mpz_set(z(high_n), z(n)), mpz_set(z(high_d), z(d));
      continue;
    }
    // n / d < low_n / low_d, all denominators positive
    mpz_mul(z(t), z(n), z(low_d));
    mpz_mul(z(u), z(low_n), z(d));
    if (mpz_cmp(z(t), z(u)) < 0) mpz_set(z(low_n), z(n)), mpz_set(z(low_d), z(d));
    mpz_mul(z(t), z(n), z(high_d));
    mpz_mul(z(u), z(high_n), z(d));
    if (mpz_cmp(z(t), z(u)) > 0) mpz_set(z(high_n), z(n)), mpz_set(z(high_d), z(d));
  }
  ResidualRange out;
  if (q.empty()) return out;
  for (auto [num, dd, r] : {std::tuple{&low_n, &low_d, &out.lowest}, std::tuple{&high_n, &high_d, &out.highest}}) {
    mpz_mul(z(*dd), z(*dd), gd);
    mpz_mul_2exp(z(*dd), z(*dd), shift);
    Rational x(*num, *dd);
    canonicalize(x);
    *r = x;
  }
  return out;
}

}  // namespace ttql
