// Rates certificates (thm1, thm2, thm3, corollary, lemma2), rule 13: every row recomputed in
// MPFI intervals (outward rounding) or exactly, and required to lie inside the certificate's
// enclosures, whose verdict must then follow and be the checker's own.
#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "checker.hpp"
#include "limits.hpp"
#include "rates_interval.hpp"

namespace chk {
namespace {

mpz_class Z(std::uint64_t n) { return mpz_class(static_cast<unsigned long>(n)); }
mpq_class Q(std::uint64_t n) { return mpq_class(Z(n)); }

// Interval arithmetic by MPFI (outward rounding: each result encloses every value of the
// operation over its operands).
Iv apply(int (*op)(mpfi_ptr, mpfi_srcptr, mpfi_srcptr), const Iv& a, const Iv& b) {
  Iv r(a.prec());
  return op(r.v, a.v, b.v), r;
}
Iv operator+(const Iv& a, const Iv& b) { return apply(mpfi_add, a, b); }
Iv operator-(const Iv& a, const Iv& b) { return apply(mpfi_sub, a, b); }
Iv operator*(const Iv& a, const Iv& b) { return apply(mpfi_mul, a, b); }
Iv operator/(const Iv& a, const Iv& b) {
  if (mpfi_has_zero(b.v)) reject("", "checker: division by an interval containing 0");
  return apply(mpfi_div, a, b);
}
Iv of(const Iv& x, int (*f)(mpfi_ptr, mpfi_srcptr)) {
  Iv r(x.prec());
  return f(r.v, x.v), r;
}
Iv ln(const Iv& x) { return of(x, mpfi_log); }
Iv ex(const Iv& x) { return of(x, mpfi_exp); }
Iv lgam(const Iv& x) {  // increasing for x >= 2
  Iv r(x.prec());
  int sign;
  return mpfr_lgamma(r.lo, &sign, x.lo, MPFR_RNDD), mpfr_lgamma(r.hi, &sign, x.hi, MPFR_RNDU), r;
}
Iv pw(const Iv& x, const mpq_class& y, mpfr_prec_t p) {  // x^y, x >= 0: 0^y = 0 (y > 0), 0^0 = 1
  return mpfr_zero_p(x.hi) || y == 0 ? Iv(mpq_class(y == 0 ? 1 : 0), p) : ex(Iv(y, p) * ln(x));
}
// n^y for an integer n >= 0 and rational y = a/b >= 0: the b-th root of n^a (both increasing,
// so rounding each step down bounds it from below) when a, b <= 64, else exp(y ln n).
Iv npow(std::uint64_t n, const mpq_class& y, mpfr_prec_t p) {
  if (n <= 1 || y == 0 || mpz_cmp_ui(y.get_num_mpz_t(), 64) > 0 || mpz_cmp_ui(y.get_den_mpz_t(), 64) > 0)
    return pw(Iv(Q(n), p), y, p);
  Iv r(p);
  for (auto [x, rnd] : {std::pair{r.lo, MPFR_RNDD}, {r.hi, MPFR_RNDU}}) {
    mpfr_set_ui(x, static_cast<unsigned long>(n), rnd);
    mpfr_pow_ui(x, x, mpz_get_ui(y.get_num_mpz_t()), rnd);
    mpfr_rootn_ui(x, x, mpz_get_ui(y.get_den_mpz_t()), rnd);
  }
  return r;
}
// sum += t^(-2c) = 1 / (t^c)^2, in place (every term is positive).
void add_inverse_square(Iv& sum, std::uint64_t t, const mpq_class& c) {
  Iv x = npow(t, c, sum.prec());
  mpfi_sqr(x.v, x.v), mpfi_inv(x.v, x.v), mpfi_add(sum.v, sum.v, x.v);
}
Iv integral(std::uint64_t a, std::uint64_t b, const mpq_class& e, mpfr_prec_t p) {  // of x^(-e) over [a, b], a >= 1
  const Iv A(Q(a), p), B(Q(b), p);
  return e == 1 ? ln(B) - ln(A) : (pw(B, 1 - e, p) - pw(A, 1 - e, p)) / Iv(1 - e, p);
}
// B_2k / (2k)! for k = 0..kTerms, exact, from sum_{j=0}^{m} C(m+1, j) B_j = 0 (m >= 1).
constexpr unsigned kTerms = 20;
const std::vector<mpq_class>& bernoulli_by_factorial() {
  static const std::vector<mpq_class> table = [] {
    std::vector<mpq_class> b{1}, out{1};
    mpq_class factorial = 1;
    for (unsigned m = 1; m <= 2 * kTerms; ++m) {
      mpq_class sum = 0;
      mpz_class binomial;
      for (unsigned j = 0; j < m; ++j) mpz_bin_uiui(binomial.get_mpz_t(), m + 1, j), sum += mpq_class(binomial) * b[j];
      b.push_back(-sum / (m + 1));
      factorial *= m;
      if (m % 2 == 0) out.push_back(b[m] / factorial);
    }
    return out;
  }();
  return table;
}
// sum_{t=a}^{b} t^(-e) for 1 <= a <= b, e >= 0: Euler-Maclaurin with kTerms Bernoulli terms,
//   int_a^b + (f(a) + f(b))/2 + sum_k B_2k/(2k)! (e)_{2k-1} (a^(-e-2k+1) - b^(-e-2k+1)) + R,
// |R| <= the last term's magnitude (|B_2K(x)| <= |B_2K| on [0, 1] and f^(2K) = (e)_2K t^(-e-2K) > 0),
// intersected with the integral test int_a^{b+1} <= sum <= f(a) + int_a^b.
Iv tail_sum(std::uint64_t a, std::uint64_t b, const mpq_class& e, mpfr_prec_t p) {
  if (e == 0) return Iv(Q(b) - Q(a) + 1, p);
  const Iv one(mpq_class(1), p), A = one / npow(a, e, p), B = one / npow(b, e, p);
  if (a == b) return A;
  Iv em = integral(a, b, e, p) + (A + B) * Iv(mpq_class(1, 2), p), da = A / Iv(Q(a), p), db = B / Iv(Q(b), p), term(p);
  const Iv a2(Q(a) * Q(a), p), b2(Q(b) * Q(b), p);
  mpq_class rising = e;  // (e)_{2k-1}
  for (unsigned k = 1; k <= kTerms; ++k) {
    term = Iv(bernoulli_by_factorial()[k] * rising, p) * (da - db), em = em + term;
    rising *= (e + 2 * k - 1) * (e + 2 * k), da = da / a2, db = db / b2;
  }
  Iv rem(p);  // R in [-|term|, |term|]
  mpfi_mag(rem.hi, term.v), mpfr_neg(rem.lo, rem.hi, MPFR_RNDD), em = em + rem;
  const Iv lower = integral(a, b + 1, e, p), upper = A + integral(a, b, e, p);
  mpfr_max(em.lo, em.lo, lower.lo, MPFR_RNDD), mpfr_min(em.hi, em.hi, upper.hi, MPFR_RNDU);
  if (mpfr_greater_p(em.lo, em.hi)) throw std::logic_error("checker: Euler-Maclaurin and the integral test disagree");
  return em;
}
// A quantity's enclosure, and its exact value where the checker knows it.
struct Value {
  Iv iv;
  std::optional<mpq_class> exact;
};
Value exactly(const mpq_class& x, mpfr_prec_t p) { return {Iv(x, p), x}; }

// A verdict at one n from the checker's own values: exact when both are, else the enclosures.
std::string own_verdict(const Value& l, const Value& r) {
  if (l.exact && r.exact) return *l.exact <= *r.exact ? "holds" : "violated";
  if (mpfr_lessequal_p(l.iv.hi, r.iv.lo)) return "holds";
  return mpfr_greater_p(l.iv.lo, r.iv.hi) ? "violated" : "undecided";
}

// The certificate's resolution 2^-r (docs/certificate-spec.md, "Verdicts"): its precision, but
// no finer than the 80-bit mantissa of a written endpoint, less 32 bits of margin.
unsigned long resolution_bits(std::uint64_t bits) { return std::min<std::uint64_t>(std::max<std::uint64_t>(bits, 53), 80) - 32; }

// Whether |x - y| <= 2^-r max(|x|, |y|) for some x in a and y in b (`every`: for all of them):
// the least (every: the largest) distance against the largest (every: the least) magnitudes.
bool within(const Iv& a, const Iv& b, unsigned long r, bool every) {
  const Iv d = a - b;
  Iv m(a.prec());
  const auto size = every ? mpfi_mig : mpfi_mag;  // mig rounds down, mag up
  size(m.lo, a.v), size(m.hi, b.v), mpfr_max(m.lo, m.lo, m.hi, MPFR_RNDN);  // exact: one of the two
  mpfr_div_2ui(m.lo, m.lo, r, every ? MPFR_RNDD : MPFR_RNDU);
  (every ? mpfi_mag : mpfi_mig)(m.hi, d.v);
  return mpfr_lessequal_p(m.hi, m.lo);
}

// Rule 13's verdicts at one n (at() names it, once rejected): a claimed holds or violated is the
// checker's own verdict; undecided, weaker than any, only where the checker cannot decide either
// or where its enclosures leave the sides within the certificate's resolution (2^-r; never two
// exact values).
template <class Where>
void redecide(const std::string& claimed, const Value& l, const Value& r, unsigned long res, const std::string& ptr,
              const Where& at) {
  const std::string v = own_verdict(l, r);
  if (claimed != "undecided" && v != claimed) reject(ptr, at() + " the checker's enclosures give '" + v + "'");
  if (claimed == "undecided" && v != "undecided" && ((l.exact && r.exact) || !within(l.iv, r.iv, res, false)))
    reject(ptr, "weaker than the checker's: " + at() + " its enclosures give '" + v + "'");
}
}  // namespace

// The sign of x 2^-scale - y, exactly: by magnitudes first, so that no huge power of two is
// formed (y is within the endpoint bound).
int compare_scaled(const mpq_class& x, std::uint64_t scale, const mpq_class& y) {
  const int sx = sgn(x), sy = sgn(y);
  if (sx != sy || sx == 0) return sx > sy ? 1 : sx < sy ? -1 : 0;
  auto log2_about = [](const mpq_class& q) {  // log2 |q| lies within 1 of this
    return static_cast<long long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) -
           static_cast<long long>(mpz_sizeinbase(q.get_den_mpz_t(), 2));
  };
  const long long gap = log2_about(x) - static_cast<long long>(scale) - log2_about(y);
  if (gap >= 2 || gap <= -2) return gap >= 2 ? sx : -sx;
  mpq_class t;
  mpq_div_2exp(t.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(scale));  // scale < bits of x + 1108
  return cmp(t, y);
}
namespace {
// own times 2^-scale is finite and inside `inner` (MPFR endpoints: no rational is compared).
bool fits(const Iv& own, std::uint64_t scale, const Iv& inner) {
  Iv t(own.prec());
  return mpfi_div_2ui(t.v, own.v, scale), mpfi_bounded_p(t.v) && mpfi_is_inside(t.v, inner.v);
}
// Rule 13: the checker's exact value, or else its enclosure, times 2^-scale, lies inside the
// certificate's (compared in MPFR: an enclosure may be far beyond any rational's size).
// `inner`, if given, is [RU(cert.lo), RD(cert.hi)] in MPFR: inside it is inside cert, without
// comparing with rationals; `n` (if not 0) is named in the message.
void inside(const Interval& cert, const Value& own, std::uint64_t scale, const std::string& ptr, std::uint64_t n = 0,
            const Iv* inner = nullptr) {
  auto scaled_text = [&] { return std::string(scale ? " times 2^-scale" : "") + (n ? " at n = " + std::to_string(n) : ""); };
  if (own.exact) {
    if (compare_scaled(*own.exact, scale, cert.lo) < 0 || compare_scaled(*own.exact, scale, cert.hi) > 0)
      reject(ptr, "does not contain the exact value " + show(*own.exact).substr(0, 80) + scaled_text());
    return;
  }
  if (inner && fits(own.iv, scale, *inner)) return;
  Iv t(own.iv.prec());
  mpfi_div_2ui(t.v, own.iv.v, scale);
  if (mpfi_bounded_p(t.v) && mpfr_cmp_q(t.lo, cert.lo.get_mpq_t()) >= 0 && mpfr_cmp_q(t.hi, cert.hi.get_mpq_t()) <= 0)
    return;
  char* text = nullptr;
  mpfr_asprintf(&text, "[%.30Rg, %.30Rg]", t.lo, t.hi);
  const std::string shown = text ? text : "?";
  mpfr_free_str(text);
  reject(ptr, "does not contain the checker's enclosure " + shown + scaled_text());
}

}  // namespace

// Rule 13: endpoints are rationals P/Q with |P| and Q below 2^1104 (spec, "Endpoint size").
Interval bounded(const Interval& i, const std::string& ptr) {
  for (const mpq_class* x : {&i.lo, &i.hi})
    if (mpz_sizeinbase(x->get_num_mpz_t(), 2) > 1104 || mpz_sizeinbase(x->get_den_mpz_t(), 2) > 1104)
      reject(ptr, "an endpoint's numerator or denominator is not below 2^1104");
  return i;
}
std::pair<std::uint64_t, std::uint64_t> row_range(const Node& row, const std::string& ptr) {
  if (!find(row, "n_from") && !find(row, "n_to")) {
    const std::uint64_t n = index(at(row, ptr, "n"), child(ptr, "n"), kMaxN + 1);
    if (n < 1) reject(child(ptr, "n"), "n >= 1");
    return {n, n};
  }
  if (find(row, "n")) reject(child(ptr, "n"), "a row has n, or n_from and n_to");
  const std::uint64_t a = index(at(row, ptr, "n_from"), child(ptr, "n_from"), kMaxN + 1),
                      b = index(at(row, ptr, "n_to"), child(ptr, "n_to"), kMaxN + 1);
  if (a < 1 || b <= a) reject(child(ptr, "n_to"), "a range row has 1 <= n_from < n_to (one n is written n)");
  return {a, b};
}

// A row's optional "scale" (absent: 0; present: at least 1).
std::uint64_t scale_of(const Node& x, const std::string& ptr) {
  const Node* s = find(x, "scale");
  if (s && index(*s, child(ptr, "scale"), 1ull << 62) == 0) reject(child(ptr, "scale"), "a scale is at least 1");
  return s ? index(*s, child(ptr, "scale"), 1ull << 62) : 0;
}

namespace {
// While alive, MPFR's widest exponent range: (n-1)^c and e^(2c) for c up to 10^15 stay finite.
struct WideExponents {
  mpfr_exp_t emin = mpfr_get_emin(), emax = mpfr_get_emax();
  WideExponents() { mpfr_set_emin(mpfr_get_emin_min()), mpfr_set_emax(mpfr_get_emax_max()); }
  ~WideExponents() { mpfr_set_emin(emin), mpfr_set_emax(emax); }
};

// The sweep carries the power sum term by term to kHead at least. The closed forms' heads,
// kSumHead terms of R(m)^-2 and kPowerHead of t^-2c, are longer than the producer's (10^4
// before, now 1024, and 64 terms), so that these enclosures are the tighter.
constexpr std::uint64_t kHead = 20000, kSumHead = 20000, kPowerHead = 128;

// alpha_n, S_n and sum_{t<=n} t^(-2c) at the rows' n (ascending: one certificate's rows):
// exact for n <= 8 or c = 0, by the recurrences, or by closed forms (constant 0 <= c <= 1
// above the producer's sweep).
class Rates {
 public:
  struct At {
    Value alpha, s;
    Iv psum;
  };
  Rates(const std::vector<mpq_class>& c, bool constant, const mpq_class& c_bound, mpfr_prec_t p,
        std::uint64_t sweep_limit, bool psum)
      : c_(c), constant_(constant), c_bound_(c_bound), p_(p), sweep_limit_(sweep_limit), psum_(psum) {}
  const mpq_class& c(std::uint64_t i) const { return constant_ ? c_[0] : c_.at(i - 1); }
  bool closed_form(std::uint64_t n) const { return constant_ && c_[0] <= 1 && n > psum_limit(); }
  // The power sum is summed term by term up to here; beyond, its tail lies between integrals.
  std::uint64_t psum_limit() const { return std::max(sweep_limit_, kHead); }

  At at(std::uint64_t n) {
    if (!constant_ && n > c_.size() + 1) reject("/rows", "row n = " + std::to_string(n) + " needs more c values");
    At q{{Iv(p_), {}}, {Iv(p_), {}}, Iv(p_)};
    if (n < n_) throw std::logic_error("checker: rates rows out of order");  // the sweep only goes up
    closed_form(n) ? closed(n, q) : sweep(n, q);
    if (constant_ && c_[0] == 0) q.alpha = q.s = exactly(1 / Q(n), p_);
    if (n <= 8 && !q.alpha.exact) {
      mpq_class w = 1 / Q(n), a = 1, sum = w * w;
      for (std::uint64_t i = 1; i < n; ++i) a *= (Q(i) + c(i)) / (Q(i) + 1);
      for (std::uint64_t k = 1; k < n; ++k) w *= (Q(n - k) + c(n - k)) / Q(n - k), sum += w * w;
      q.alpha = exactly(a, p_), q.s = exactly(sum, p_);
    }
    return q;
  }

 private:
  std::vector<mpq_class> c_;
  bool constant_;
  mpq_class c_bound_;
  mpfr_prec_t p_;
  std::uint64_t sweep_limit_;
  bool psum_;
  std::uint64_t n_ = 1;
  Iv a_{mpq_class(1), p_}, u_{mpq_class(1), p_}, ps_{mpq_class(1), p_}, t_{p_}, f_{p_}, c_iv_{c_[0], p_};
  std::optional<std::pair<Iv, Iv>> heads_;

  // alpha_{m+1} = alpha_m (m + c_m)/(m + 1), u_{m+1} = 1 + ((m + c_m)/m)^2 u_m, S_n = u_n / n^2,
  // in place, from an enclosure of c_m (c_iv_ holds a constant c throughout).
  void sweep(std::uint64_t n, At& q) {
    for (; n_ < n; ++n_) {
      if (!constant_) mpfi_set_q(c_iv_.v, c(n_).get_mpq_t());
      mpfi_add_ui(t_.v, c_iv_.v, n_), mpfi_div_ui(f_.v, t_.v, n_ + 1), mpfi_mul(a_.v, a_.v, f_.v);
      mpfi_div_ui(f_.v, t_.v, n_), mpfi_sqr(f_.v, f_.v), mpfi_mul(u_.v, u_.v, f_.v), mpfi_add_ui(u_.v, u_.v, 1);
      if (psum_ && n_ + 1 <= psum_limit()) add_inverse_square(ps_, n_ + 1, c_bound_);
    }
    q.alpha.iv = a_, q.psum = ps_;
    mpfi_div_ui(q.s.iv.v, u_.v, static_cast<unsigned long>(n)), mpfi_div_ui(q.s.iv.v, q.s.iv.v, static_cast<unsigned long>(n));
    if (n > psum_limit())  // the tail from B+1 to n: Euler-Maclaurin within the integral test
      q.psum = q.psum + tail_sum(psum_limit() + 1, n, 2 * c_bound_, p_);
  }
  // sum_{m<=kSumHead} R(m)^-2, R(m) = Gamma(m+c)/Gamma(m), R(1) = Gamma(1+c), and
  // sum_{t<=kPowerHead} t^-2c: once per certificate.
  const std::pair<Iv, Iv>& head_sums(const Iv& lg1c) {
    if (heads_) return *heads_;
    const mpq_class& c = c_[0];
    Iv r = ex(lg1c), sum = Iv(mpq_class(1), p_) / (r * r), ps(mpq_class(1), p_), t(p_);
    const mpz_class den = c.get_den();
    for (std::uint64_t m = 1; m < kSumHead; ++m) {  // R(m+1) = R(m) (m + c)/m, in place
      mpfi_mul_z(r.v, r.v, mpz_class(den * Z(m) + c.get_num()).get_mpz_t()), mpfi_div_z(r.v, r.v, mpz_class(den * Z(m)).get_mpz_t());
      mpfi_sqr(t.v, r.v), mpfi_inv(t.v, t.v), mpfi_add(sum.v, sum.v, t.v);
      if (psum_ && m < kPowerHead) add_inverse_square(ps, m + 1, c);
    }
    return heads_.emplace(sum, ps);
  }
  // Gamma-function forms: lnGamma(1+c) = lnGamma(2+c) - ln(1+c) keeps lgamma on [2, inf);
  // S_n = R(n)^2/n^2 sum_m R(m)^-2, the tail beyond kSumHead by Wendel's inequality
  // m^-2c <= R(m)^-2 <= m^-2c (1 + c/m)^(2-2c) and the Euler-Maclaurin sum of m^-2c.
  void closed(std::uint64_t n, At& q) {
    const mpq_class& c = c_[0];
    const Iv N(Q(n), p_), C(c, p_), one(mpq_class(1), p_), lg1c = lgam(Iv(2 + c, p_)) - ln(Iv(1 + c, p_));
    q.alpha.iv = ex(lgam(N + C + one) - ln(N + C) - lg1c - lgam(N + one));  // lnGamma(n+c) via n+c+1
    const auto& [sum, ps] = head_sums(lg1c);
    const Iv plain = tail_sum(kSumHead + 1, n, 2 * c, p_);
    const Iv widened = plain * pw(Iv(1 + c / Q(kSumHead + 1), p_), 2 - 2 * c, p_);
    Iv tail = plain;
    mpfr_set(tail.hi, widened.hi, MPFR_RNDU);
    const Iv rn = ex(lgam(N + C + one) - ln(N + C) - (lgam(N + one) - ln(N)));
    q.s.iv = rn * rn * (sum + tail) / (N * N);
    if (psum_) q.psum = ps + tail_sum(kPowerHead + 1, n, 2 * c, p_);
  }
};

// The hull of the first `count` values (no exact values: a block is never one n).
Rates::At hull(const std::vector<Rates::At>& values, std::size_t count) {
  Rates::At h = values[0];
  h.alpha.exact.reset(), h.s.exact.reset();
  for (std::size_t i = 1; i < count; ++i)
    for (auto [to, from] : {std::pair{&h.alpha.iv, &values[i].alpha.iv}, {&h.s.iv, &values[i].s.iv}, {&h.psum, &values[i].psum}})
      mpfi_union(to->v, to->v, from->v);
  return h;
}

// A row's n: in [1, kMaxN], above the previous row's.
std::uint64_t row_n(const Node& n, const std::string& ptr, std::uint64_t previous) {
  const std::uint64_t v = index(n, ptr, kMaxN + 1);
  if (v < 1 || v <= previous) reject(ptr, "n >= 1, strictly increasing");
  return v;
}

// Rows in (hypothesis, conclusion) pairs per (a, b): a < b as a <= b - 1, and
// sum_{i=a}^{b} 1/i <= 1/a + ln b - ln a.
void verify_lemma2(const Node& params, const std::vector<Node>& rows, const std::vector<Node>& outside, mpfr_prec_t p,
                   unsigned long res) {
  expect_keys(params, "/params", {"gamma_beta", "form"});
  if (str_at(params, "/params", "gamma_beta") != "-" || str_at(params, "/params", "form") != "hypothesis+conclusion")
    reject("/params", "lemma2 has gamma_beta '-' and form 'hypothesis+conclusion'");
  if (!outside.empty() || rows.size() % 2)
    reject("/rows", "rows in (hypothesis, conclusion) pairs, none outside the domain");
  std::set<std::pair<std::uint64_t, std::uint64_t>> seen;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string rp = child("/rows", i);
    expect_keys(rows[i], rp, {"a", "b", "part", "lhs", "rhs", "verdict"});
    const std::uint64_t a = index(at(rows[i], rp, "a"), child(rp, "a"), kMaxN + 1),
                        b = index(at(rows[i], rp, "b"), child(rp, "b"), kMaxN + 1);
    if (a < 1 || b < a) reject(rp, "needs 1 <= a <= b");
    if (str_at(rows[i], rp, "part") != (i % 2 ? "conclusion" : "hypothesis") ||
        (i % 2 ? !(at(rows[i - 1], rp, "a") == at(rows[i], rp, "a")) ||
                     !(at(rows[i - 1], rp, "b") == at(rows[i], rp, "b"))
               : !seen.emplace(a, b).second))
      reject(rp, "each (a, b) once: its hypothesis row, then its conclusion row");
    const Interval l = bounded(interval(at(rows[i], rp, "lhs"), child(rp, "lhs")), child(rp, "lhs")),
                   r = bounded(interval(at(rows[i], rp, "rhs"), child(rp, "rhs")), child(rp, "rhs"));
    if (i % 2 == 0) {  // exact points: their verdict is exact
      if (!(l == Interval{Q(a), Q(a)}) || !(r == Interval{Q(b) - 1, Q(b) - 1})) reject(rp, "the hypothesis a < b is a <= b - 1");
      expect_verdict(rows[i], rp, l, r);
      continue;
    }
    Value L{Iv(p), {}};
    if (b - a <= 200 && l.lo == l.hi) {  // a point lhs (the producer's for b - a <= 200) is checked exactly
      mpq_class sum = 0;
      for (std::uint64_t k = a; k <= b; ++k) sum += 1 / Q(k);
      L = exactly(sum, p);
    } else {  // sum_{k=a}^{b} 1/k: 2001 terms summed, the rest by tail_sum (tight that far from 1)
      for (std::uint64_t k = a; k <= std::min(b, a + 2000); ++k) L.iv = L.iv + Iv(1 / Q(k), p);
      if (b > a + 2000) L.iv = L.iv + tail_sum(a + 2001, b, 1, p);
    }
    const Value R = a == b ? exactly(1 / Q(a), p) : Value{Iv(1 / Q(a), p) + ln(Iv(Q(b), p)) - ln(Iv(Q(a), p)), {}};
    inside(l, L, 0, child(rp, "lhs")), inside(r, R, 0, child(rp, "rhs"));
    expect_verdict(rows[i], rp, l, r);
    redecide(str_at(rows[i], rp, "verdict"), L, R, res, child(rp, "verdict"),
             [&] { return "at (a, b) = (" + std::to_string(a) + ", " + std::to_string(b) + ")"; });
  }
}

// x >= 0 rounded up to 3 significant decimal digits, as the producer rounds beta*.
mpq_class round_up_3_digits(const mpq_class& x) {
  auto power = [](long e) {
    mpz_class t;
    mpz_ui_pow_ui(t.get_mpz_t(), 10, static_cast<unsigned long>(e < 0 ? -e : e));
    return e >= 0 ? mpq_class(t) : mpq_class(1, t);
  };
  long k = static_cast<long>(mpz_sizeinbase(x.get_num_mpz_t(), 10)) -
           static_cast<long>(mpz_sizeinbase(x.get_den_mpz_t(), 10));
  while (x != 0 && x >= power(k)) ++k;
  while (x != 0 && x < power(k - 1)) --k;  // now 10^(k-1) <= x < 10^k
  mpz_class n;
  const mpq_class scaled = x * power(3 - k);
  mpz_cdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  return mpq_class(n) / power(3 - k);
}

}  // namespace

bool is_rates_theorem(const std::string& t) {
  return t == "thm1" || t == "thm2" || t == "thm3" || t == "corollary" || t == "lemma2";
}

std::vector<std::pair<mpq_class, std::string>> rate_origins(Context& ctx) {
  const mpq_class& gamma = ctx.pair.target.gamma;
  std::vector<std::pair<mpq_class, std::string>> out{{gamma, "1"}};
  mpq_class mne = 0;  // a lower bound on MNE(Q_0 = 0) = max |Q2*|
  const QGrid& q = ctx.qstar("qstar-target.json", "/params/beta_star").q;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.lo.sign(i) > 0 || q.hi.sign(i) < 0) mne = std::max(mne, q.lo.sign(i) > 0 ? q.lo[i] : mpq_class(-q.hi[i]));
  if (mne == 0) return out;
  const mpq_class c = gamma * round_up_3_digits(ctx.delta("/params/beta_star").hi / mne);
  if (c != gamma) out.emplace_back(c, "delta/mne(0)");
  return out;
}

void verify_rates_origin(const Node& doc, Context& ctx) {
  const Node& params = at(doc, "", "params");
  if (str_at(params, "/params", "gamma_beta") == "sequence")
    reject("/params/beta_star", "a pair's rates have a constant c");
  const mpq_class c = rational(at(params, "/params", "gamma_beta"), "/params/gamma_beta");
  std::string expected = "given";
  for (const auto& [value, name] : rate_origins(ctx))
    if (value == c && expected == "given") expected = name;
  if (str_at(params, "/params", "beta_star") != expected)
    reject("/params/beta_star", "c = " + show(c) + " is the pair's beta* origin '" + expected + "'");
  if (str_at(doc, "", "theorem") == "thm1" &&
      (rational(at(params, "/params", "e1"), "/params/e1") != 1 ||
       rational(at(params, "/params", "delta"), "/params/delta") != mpq_class(1, 20)))
    reject("/params", "the pair job's Theorem 1 rows have e1 = 1 and delta = 1/20");
  if (str_at(doc, "", "theorem") == "thm1" && str_at(params, "/params", "form") == "corrected") {
    const Mdp& target = ctx.pair.target;
    const auto [r_min, r_max] = min_max(target.r);
    if (std::stoull(at(params, "/params", "pairs").text) != target.real_pairs())
      reject("/params/pairs", "the target has |S||A| = " + std::to_string(target.real_pairs()) + " real (s, a) pairs");
    if (rational(at(params, "/params", "range"), "/params/range") != target.gamma * (r_max - r_min) / (1 - target.gamma))
      reject("/params/range", "not the target's gamma (r_max - r_min) / (1 - gamma)");
  }
}

void verify_rates(const Node& doc, std::size_t bytes) {
  const std::string& theorem = str_at(doc, "", "theorem");
  const Node& params = at(doc, "", "params");
  const std::uint64_t bits = index(at(doc, "", "precision_bits"), "/precision_bits", kMaxN);
  if (bits > kMaxPrecisionBits) beyond_limit("/precision_bits", "at most " + std::to_string(kMaxPrecisionBits));
  const mpfr_prec_t p = static_cast<mpfr_prec_t>(std::max<std::uint64_t>(bits, 53)) + 32;
  const unsigned long res = resolution_bits(bits);
  const auto &rows = array(at(doc, "", "rows"), "/rows"),
             &outside = array(at(doc, "", "outside_domain"), "/outside_domain");
  if (rows.size() > kMaxRows || outside.size() > kMaxRows)
    beyond_limit("/rows", "at most " + std::to_string(kMaxRows) + " rows");
  if (rows.empty()) reject("/rows", "a rates certificate has at least one row");
  if (theorem == "lemma2") return verify_lemma2(params, rows, outside, p, res);

  if (theorem == "thm1" && str_at(params, "/params", "form") == "corrected")
    expect_keys(params, "/params", {"gamma_beta", "form", "e1", "delta", "pairs", "range", "n"}, {"beta_star", "c_sequence"});
  else if (theorem == "thm1")
    expect_keys(params, "/params", {"gamma_beta", "form", "e1", "delta", "n"}, {"beta_star", "c_sequence"});
  else
    expect_keys(params, "/params", {"gamma_beta", "form", "n"}, {"beta_star", "c_sequence"});
  const std::string& form = str_at(params, "/params", "form");
  const bool constant = str_at(params, "/params", "gamma_beta") != "sequence";
  if (constant == (find(params, "c_sequence") != nullptr))
    reject("/params/c_sequence", "present iff gamma_beta is 'sequence'");
  std::vector<mpq_class> cs;
  if (constant)
    cs.push_back(rational(at(params, "/params", "gamma_beta"), "/params/gamma_beta"));
  else if (const auto& seq = array(at(params, "/params", "c_sequence"), "/params/c_sequence");
           seq.size() > kMaxSequence)
    beyond_limit("/params/c_sequence", "at most " + std::to_string(kMaxSequence) + " values");
  else
    for (std::size_t i = 0; i < seq.size(); ++i) cs.push_back(rational(seq[i], child("/params/c_sequence", i)));
  if (cs.empty()) reject("/params/c_sequence", "expected at least one value");
  if (*std::min_element(cs.begin(), cs.end()) < 0) reject("/params/gamma_beta", "gamma*beta must be >= 0");
  // The theorems assume beta_i <= beta*: a sequence's bound is the bound at its largest c_i.
  const mpq_class c = *std::max_element(cs.begin(), cs.end());
  // (n-2)^(2c) at n = 1 is (-1)^(2c): defined only as an integer power.
  const bool integer_2c = mpq_class(2 * c).get_den() == 1, undefined_at_1 = form == "intermediate" && !integer_2c;
  // Rows: single n or range rows, ascending and disjoint; with outside_domain, exactly the
  // grid params.n (so a range's ends cannot move without leaving an n out or in twice).
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  std::vector<std::uint64_t> undefined;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ranges.push_back(row_range(rows[i], child("/rows", i)));
    if (i && ranges[i].first <= ranges[i - 1].second)
      reject(child("/rows", i), "rows' n ascending and disjoint (a range row's n_from above the previous row's n)");
  }
  for (std::size_t i = 0; i < outside.size(); ++i) {
    undefined.push_back(row_n(outside[i], child("/outside_domain", i), undefined.empty() ? 0 : undefined.back()));
    if (!(undefined.back() == 1 && undefined_at_1))
      reject(child("/outside_domain", i), "the formula is defined at this n");
  }
  {
    NRanges covered = ranges;
    for (std::uint64_t n : undefined) covered.emplace_back(n, n);
    std::sort(covered.begin(), covered.end());
    for (std::size_t i = 1; i < covered.size(); ++i)
      if (covered[i].first <= covered[i - 1].second)
        reject("/outside_domain", "n = " + std::to_string(covered[i].first) + " is both a row and outside the domain");
    const NRanges grid = n_ranges(at(params, "/params", "n"), "/params/n");
    if (canonical_ranges(covered) != canonical_ranges(grid))
      reject("/params/n", "the rows and outside_domain cover " + canonical_ranges(covered).substr(0, 80) +
                              ", not exactly this grid (an n missing, added or in two rows)");
  }
  std::uint64_t grid_n = undefined.size();
  for (const auto& [a, b] : ranges) grid_n += b - a + 1;
  const WideExponents wide;
  Rates rates(cs, constant, c, p, std::max<std::uint64_t>(1000, 10 * grid_n), form == "intermediate");
  {  // the work limit (docs/certificate-spec.md, "Limits"), before any n is evaluated
    const double P = static_cast<double>(p) / 160, f = std::sqrt(P);
    std::uint64_t swept = 0, swept_n = 0, closed = 0;
    for (const auto& [a, b] : ranges) {
      // closed_form(n) holds exactly above psum_limit() (a constant 0 <= c <= 1): the first
      // closed-form n of [a, b] is the larger of a and psum_limit() + 1, if b is one.
      const std::uint64_t lo = rates.closed_form(b) ? std::max(a, rates.psum_limit() + 1) : b + 1;
      closed += b + 1 - lo;
      if (lo > a) swept_n += lo - a, swept = lo - 1;
    }
    if (swept > kMaxSweptN)
      beyond_limit("/rows", "n above " + std::to_string(kMaxSweptN) + " needs a constant 0 <= c <= 1");
    const double steps = static_cast<double>(swept + (closed ? kSumHead : 0)) +
                         (form == "intermediate" ? 2.0 * static_cast<double>(std::min(swept, rates.psum_limit())) : 0);
    const double work = f * (steps + 30.0 * static_cast<double>(swept_n)) + 500 * P * static_cast<double>(closed);
    const double budget = std::max(kMaxRatesWork, kRatesWorkPerByte * static_cast<double>(bytes));
    if (work > budget)
      beyond_limit("/rows", "these rows need " + std::to_string(static_cast<std::uint64_t>(work)) +
                                " work units, more than " + std::to_string(static_cast<std::uint64_t>(budget)));
  }
  const Iv C(c, p), one(mpq_class(1), p),
      e2c = ex(Iv(2 * c, p)), C1 = Iv(1 + c, p) * ex((Iv(mpq_class(1, 2), p) - ln(Iv(mpq_class(2), p))) * C);
  const bool is_thm1 = theorem == "thm1" && (form == "rhs" || form == "corrected");
  // printed: sqrt(ln(1/delta) S/2); corrected: range sqrt(ln(2 pairs/delta) S/2) (docs/experiments.md)
  mpq_class e1, delta, log_argument = 1, range_factor = 1;
  if (is_thm1) {
    e1 = rational(at(params, "/params", "e1"), "/params/e1"), delta = rational(at(params, "/params", "delta"), "/params/delta");
    if (e1 < 0 || delta <= 0 || delta >= 1) reject("/params", "needs e1 >= 0 and 0 < delta < 1");
    log_argument = 1 / delta;
    if (form == "corrected") {
      const std::uint64_t pairs = index(at(params, "/params", "pairs"), "/params/pairs", kMaxCorrectedPairs + 1);
      if (pairs == 0) reject("/params/pairs", "|S||A| is at least 1");
      range_factor = rational(at(params, "/params", "range"), "/params/range");
      if (range_factor < 0) reject("/params/range", "a range is at least 0");
      log_argument = 2 * mpq_class(static_cast<unsigned long>(pairs)) / delta;
    }
  }
  // The two sides at n: the checker's own enclosures (or exact values).
  const Iv one_minus_2c(1 - 2 * c, p), corollary_k = e2c * Iv(c > mpq_class(1, 2) ? 2 * c / (2 * c - 1) : mpq_class(1), p),
      half_log = is_thm1 ? ln(Iv(log_argument, p)) / Iv(mpq_class(2), p) : one, E1(e1, p), Range(range_factor, p);
  // The two sides at every n of [n0, n1] (at n0 alone if n0 = n1), from q's enclosures of alpha,
  // S and the power sum (for a block: their hull over its n): each formula's natural interval
  // extension in N = [n0, n1] encloses its value at every n of the block. Exact values: one n only.
  auto sides = [&](std::uint64_t n0, std::uint64_t n1, const Rates::At& q) -> std::pair<Value, Value> {
    const std::uint64_t n = n0;
    const Value &A = q.alpha, &S = q.s;
    Iv N(p);
    mpfi_interv_ui(N.v, static_cast<unsigned long>(n0), static_cast<unsigned long>(n1));
    auto bound = [&](const Iv& own) { return c == 0 ? exactly(1 / Q(n), p) : Value{own, {}}; };  // 1/n at c = 0
    // m^c over m in [a, a + n1 - n0]: increasing in m (c >= 0), so from its two ends.
    auto powers = [&](std::uint64_t a) {
      Iv r = npow(a, c, p);
      if (n1 == n0) return r;
      const Iv top = npow(a + (n1 - n0), c, p);  // named: mpfr_set is a macro, a temporary would not outlive it
      mpfr_set(r.hi, top.hi, MPFR_RNDU);
      return r;
    };
    // n^c once; every power of n below is formed from it ((n-1)^c and (n-2)^c where named).
    const Iv P = c == 0 ? one : powers(n), P2 = P * P;
    if (theorem == "thm3" && form == "middle") return {A, bound(powers(n - 1) / N * C1)};
    if (theorem == "thm3" && form == "final") return {A, bound(C1 * P / N)};  // C1 / n^(1-c)
    if (theorem == "thm2" && form == "intermediate") {
      // (n-2)^(2c); at n = 1 the integer power (-1)^(2c) (2c an integer there).
      const Iv base = n >= 2 ? of(powers(n - 2), mpfi_sqr)
                             : Iv(mpq_class(mpz_even_p(mpq_class(2 * c).get_num_mpz_t()) ? 1 : -1), p);
      return {S, bound(base / (N * N) * e2c * q.psum)};
    }
    if (theorem == "thm2" && form == "printed") {
      if (c == mpq_class(1, 2)) return {S, bound((N - Iv(mpq_class(2), p)) / (N * N) * e2c * (one + ln(N)))};
      // e^(2c) / n^(2-2c) * ((n^(1-2c) - 1)/(1-2c) + 1), with n^(2-2c) = n^2/P^2, n^(1-2c) = n/P^2
      return {S, bound(e2c * P2 / (N * N) * ((N / P2 - one) / one_minus_2c + one))};
    }
    if (theorem == "corollary" && form == "constant") {
      if (c < mpq_class(1, 2))
        return {S.exact ? exactly(Q(n) * *S.exact, p) : Value{N * S.iv, {}},
                c == 0 ? exactly(1, p) : Value{e2c / one_minus_2c, {}}};
      if (c == mpq_class(1, 2)) return {{N * S.iv / (one + ln(N)), {}}, {ex(one), {}}};
      return {{N * N / P2 * S.iv, {}}, {corollary_k, {}}};  // n^(2-2c) S_n
    }
    if (is_thm1) {
      const Value v{A.iv * E1 + Range * of(half_log * S.iv, mpfi_sqrt), {}};
      return {v, v};
    }
    reject("/params/form", "unknown theorem/form " + theorem + "/" + form);
  };
  // Chunks of a range row: short enough that a block's interval of n widens each side by about
  // (1 + c) 2^-14 of its size at most, so that blocks decide where the verdict is not close.
  const std::uint64_t c_whole = c > 1024 ? 0 : mpz_class(c.get_num() / c.get_den()).get_ui() + 1;
  auto chunk_length = [&](std::uint64_t n) -> std::uint64_t {
    if (c == 0 || c_whole == 0) return 1;
    return std::clamp<std::uint64_t>(n / (16384 * c_whole), 1, 4096);
  };
  std::vector<Rates::At> chunk;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string rp = child("/rows", i), lp = child(rp, "lhs"), hp = child(rp, "rhs"), vp = child(rp, "verdict");
    const Node& row = rows[i];
    const auto [n_from, n_to] = ranges[i];
    const bool range = n_to != n_from;
    if (range) expect_keys(row, rp, {"n_from", "n_to", "lhs", "rhs", "verdict"}, {"scale"});
    else expect_keys(row, rp, {"n", "lhs", "rhs", "verdict"}, {"scale", "terms"});
    if (range && n_from <= 8)  // the exact rows, one per n (after the limits: a limit is exit 2)
      reject(child(rp, "n_from"), "a row of its own for each n <= 8 (a range row starts above 8)");
    if (const Node* terms = find(row, "terms"))  // informational: typed and bounded only
      for (const auto& m : terms->members) {
        const std::string tp = child(child(rp, "terms"), m.key);
        expect_keys(m.value, tp, {"lo", "hi"}, {"scale"}), scale_of(m.value, tp);
        bounded(Interval{rational(at(m.value, tp, "lo"), child(tp, "lo")), rational(at(m.value, tp, "hi"), child(tp, "hi"))}, tp);
      }
    // lhs and rhs enclose the two sides times 2^-scale (a positive factor: the verdict is the
    // same) at every n of the row: for a range row, their hull.
    const std::uint64_t scale = scale_of(row, rp);
    const Interval l = bounded(interval(at(row, rp, "lhs"), lp), lp), r = bounded(interval(at(row, rp, "rhs"), hp), hp);
    if (n_from == 1 && undefined_at_1) reject(child(rp, range ? "n_from" : "n"), "outside the formula's domain");
    const std::string& claimed = str_at(row, rp, "verdict");
    if (is_thm1) {
      if (!(l == r)) reject(hp, "an enclosure row has rhs = lhs");
      if (claimed != "value") reject(child(rp, "verdict"), "an enclosure is a value");
    } else if (range && claimed != "holds" && claimed != "violated" && claimed != "undecided") {
      reject(child(rp, "verdict"), "holds, violated or undecided");
    }
    Iv inner_l(p + 64), inner_r(p + 64);  // the rows' enclosures rounded inward, for quick comparisons
    for (auto [inner, cert] : {std::pair{&inner_l, &l}, {&inner_r, &r}})
      mpfr_set_q(inner->lo, cert->lo.get_mpq_t(), MPFR_RNDU), mpfr_set_q(inner->hi, cert->hi.get_mpq_t(), MPFR_RNDD);
    // A range row's n in chunks: each first as one block (fits: its enclosures times 2^-scale lie
    // inside the row's, rounded inward, and prove the verdict), else n by n, naming the first n
    // that fails. A block claims nothing beyond what holds at each of its n.
    for (std::uint64_t n = n_from; n <= n_to;) {
      const std::uint64_t last = n + std::min(n_to - n, chunk_length(n) - 1);
      for (std::uint64_t k = n; k <= last; ++k) {
        const Rates::At& q = rates.at(k);
        if (chunk.size() <= k - n) chunk.push_back(q);
        else chunk[k - n] = q;
      }
      if (last > n) {
        const Rates::At h = hull(chunk, last - n + 1);
        const auto [L, R] = sides(n, last, h);
        // undecided: the block shows every n within the resolution, else n by n
        if (fits(L.iv, scale, inner_l) && fits(R.iv, scale, inner_r) &&
            (is_thm1 || (claimed == "undecided" ? within(L.iv, R.iv, res, true) : own_verdict(L, R) == claimed))) {
          n = last + 1;
          continue;
        }
      }
      for (std::uint64_t k = n; k <= last; ++k) {
        const auto [L, R] = sides(k, k, chunk[k - n]);
        inside(l, L, scale, lp, range ? k : 0, &inner_l), inside(r, R, scale, hp, range ? k : 0, &inner_r);
        if (is_thm1) continue;
        if (!range) expect_verdict(row, rp, l, r);  // after the sides: a wrong side is named first
        // A verdict is a claim about each n of the row: re-decided here.
        redecide(claimed, L, R, res, vp, [k] { return "at n = " + std::to_string(k); });
      }
      n = last + 1;
    }
  }
}

}  // namespace chk
