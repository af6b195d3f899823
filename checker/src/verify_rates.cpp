// Rates certificates (thm1, thm2, thm3, corollary, lemma2): every row recomputed with this
// file's own interval code (MPFR, directed rounding) or exactly, and required to lie inside
// the certificate's enclosures, whose verdict must then follow.
#include <mpfr.h>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>

#include "checker.hpp"

namespace chk {
namespace {

class Iv {  // [lo, hi] with lo rounded down and hi up
 public:
  explicit Iv(mpfr_prec_t p) {  // [0, 0]
    init(p);
    mpfr_set_zero(lo, 1);
    mpfr_set_zero(hi, 1);
  }
  Iv(const mpq_class& x, mpfr_prec_t p) {
    init(p);
    mpfr_set_q(lo, x.get_mpq_t(), MPFR_RNDD);
    mpfr_set_q(hi, x.get_mpq_t(), MPFR_RNDU);
  }
  Iv(const Iv& o) { init(mpfr_get_prec(o.lo)), mpfr_set(lo, o.lo, MPFR_RNDD), mpfr_set(hi, o.hi, MPFR_RNDU); }
  Iv& operator=(const Iv& o) {
    mpfr_set(lo, o.lo, MPFR_RNDD);
    mpfr_set(hi, o.hi, MPFR_RNDU);
    return *this;
  }
  ~Iv() { mpfr_clears(lo, hi, nullptr); }
  mpfr_t lo, hi;
  mpfr_prec_t prec() const { return mpfr_get_prec(lo); }

 private:
  void init(mpfr_prec_t p) { mpfr_inits2(p, lo, hi, nullptr); }
};

using Op = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);
Iv corners(const Iv& a, const Iv& b, Op op) {  // min and max over the four endpoint pairs
  Iv r(a.prec());
  mpfr_t t;
  mpfr_init2(t, a.prec());
  bool first = true;
  for (mpfr_srcptr x : {a.lo, a.hi})
    for (mpfr_srcptr y : {b.lo, b.hi}) {
      op(t, x, y, MPFR_RNDD);
      if (first || mpfr_less_p(t, r.lo)) mpfr_set(r.lo, t, MPFR_RNDD);
      op(t, x, y, MPFR_RNDU);
      if (first || mpfr_greater_p(t, r.hi)) mpfr_set(r.hi, t, MPFR_RNDU);
      first = false;
    }
  mpfr_clear(t);
  return r;
}
Iv operator+(const Iv& a, const Iv& b) {
  Iv r(a.prec());
  mpfr_add(r.lo, a.lo, b.lo, MPFR_RNDD);
  mpfr_add(r.hi, a.hi, b.hi, MPFR_RNDU);
  return r;
}
Iv operator-(const Iv& a, const Iv& b) {
  Iv r(a.prec());
  mpfr_sub(r.lo, a.lo, b.hi, MPFR_RNDD);
  mpfr_sub(r.hi, a.hi, b.lo, MPFR_RNDU);
  return r;
}
Iv operator*(const Iv& a, const Iv& b) { return corners(a, b, mpfr_mul); }
Iv operator/(const Iv& a, const Iv& b) {
  if (mpfr_sgn(b.lo) <= 0 && mpfr_sgn(b.hi) >= 0) reject("", "checker: division by an interval containing 0");
  return corners(a, b, mpfr_div);
}
using Fn = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
Iv up(const Iv& x, Fn f) {  // increasing functions
  Iv r(x.prec());
  f(r.lo, x.lo, MPFR_RNDD);
  f(r.hi, x.hi, MPFR_RNDU);
  return r;
}
Iv ln(const Iv& x) { return up(x, mpfr_log); }
Iv ex(const Iv& x) { return up(x, mpfr_exp); }
Iv lgam(const Iv& x) {  // increasing for x >= 2
  Iv r(x.prec());
  int sign;
  mpfr_lgamma(r.lo, &sign, x.lo, MPFR_RNDD);
  mpfr_lgamma(r.hi, &sign, x.hi, MPFR_RNDU);
  return r;
}
// x^y for x > 0, with 0^y = 0 (y > 0) and 0^0 = 1.
Iv pw(const Iv& x, const mpq_class& y, mpfr_prec_t p) {
  if (mpfr_zero_p(x.hi)) return Iv(y == 0 ? mpq_class(1) : mpq_class(0), p);
  return y == 0 ? Iv(mpq_class(1), p) : ex(Iv(y, p) * ln(x));
}
mpq_class Q(std::uint64_t n) { return mpq_class(mpz_class(std::to_string(n), 10)); }

// sum += t^e for an integer t >= 1 and e = [e.lo, e.hi]: t^e is increasing in e, and
// mpfr_pow is correctly rounded in each direction.
void add_power(Iv& sum, std::uint64_t t, const Iv& e, mpfr_ptr scratch_t, mpfr_ptr scratch) {
  mpfr_set_ui(scratch_t, static_cast<unsigned long>(t), MPFR_RNDN);  // exact: t < 2^64 fits the precision
  mpfr_pow(scratch, scratch_t, e.lo, MPFR_RNDD);
  mpfr_add(sum.lo, sum.lo, scratch, MPFR_RNDD);
  mpfr_pow(scratch, scratch_t, e.hi, MPFR_RNDU);
  mpfr_add(sum.hi, sum.hi, scratch, MPFR_RNDU);
}

// alpha_n, S_n, sum_{t<=n} t^(-2c) for the rows' n, own recurrences and closed forms.
struct Quantities {
  Iv alpha, s, psum;
  bool exact = false;
  mpq_class alpha_q, s_q;
};

// integral_a^b x^(-e) dx for 1 <= a <= b.
Iv integral(std::uint64_t a, std::uint64_t b, const mpq_class& e, mpfr_prec_t p) {
  const mpq_class t = 1 - e;
  const Iv A(Q(a), p), B(Q(b), p);
  if (t == 0) return ln(B) - ln(A);
  return (pw(B, t, p) - pw(A, t, p)) / Iv(t, p);
}

class Rates;
// One Rates per (c, precision, grid size, power sum): a pair's six series of one c share it.
Rates& shared_rates(const std::vector<mpq_class>& c, bool constant, mpfr_prec_t p, std::uint64_t sweep_limit, bool need_psum);

class Rates {
 public:
  // Mirrors the producer's split: the recurrence up to sweep_limit, closed forms above it
  // (constant 0 <= c <= 1), with a longer exact head so that this enclosure is the tighter.
  Rates(const std::vector<mpq_class>& c, bool constant, mpfr_prec_t p, std::uint64_t sweep_limit, bool need_psum)
      : c_(c), constant_(constant), p_(p), sweep_limit_(sweep_limit), need_psum_(need_psum) {}
  const mpq_class& c(std::uint64_t i) const { return constant_ ? c_[0] : c_.at(i - 1); }

  Quantities at(std::uint64_t n) {  // memoized: certificates with the same c share one Rates
    if (auto it = memo_.find(n); it != memo_.end()) return it->second;
    Quantities q = compute(n);
    memo_.emplace(n, q);
    return q;
  }

 private:
  Quantities compute(std::uint64_t n) {
    if (!constant_ && n > c_.size() + 1) reject("", "row n = " + std::to_string(n) + " needs more c values");
    Quantities q{Iv(p_), Iv(p_), Iv(p_), false, 0, 0};
    if (n <= 8 || (constant_ && c_[0] == 0)) {
      q.exact = true;
      q.alpha_q = 1;
      mpq_class w = 1 / Q(n);
      q.s_q = w * w;
      for (std::uint64_t i = 1; i < n && !(constant_ && c_[0] == 0); ++i) q.alpha_q *= (Q(i) + c(i)) / (Q(i) + 1);
      for (std::uint64_t k = 1; k < n && !(constant_ && c_[0] == 0); ++k) {
        w *= (Q(n - k) + c(n - k)) / Q(n - k);
        q.s_q += w * w;
      }
      if (constant_ && c_[0] == 0) q.alpha_q = q.s_q = 1 / Q(n);
    }
    if (n > std::max(sweep_limit_, kHead) && constant_ && c_[0] <= 1) return closed(n, q);
    if (n < n_) return Rates(c_, constant_, p_, sweep_limit_, need_psum_).compute(n);  // another certificate went further
    advance_to(n);
    q.alpha = a_, q.s = u_ / Iv(Q(n) * Q(n), p_), q.psum = power_sum_to(n);
    return q;
  }

  std::vector<mpq_class> c_;
  bool constant_;
  mpfr_prec_t p_;
  std::uint64_t sweep_limit_;
  bool need_psum_;
  static constexpr std::uint64_t kHead = 20000;  // twice the producer's: this enclosure is the tighter
  std::optional<std::pair<Iv, Iv>> head_sums_;   // sum_{m<=kHead} R(m)^-2 and m^-2c, computed once
  static constexpr unsigned long kMaxSweepN = 10000000;
  std::uint64_t n_ = 1;
  Iv a_{mpq_class(1), p_}, u_{mpq_class(1), p_}, ps_{mpq_class(1), p_};
  std::optional<std::uint64_t> ps_stop_;  // the power sum's terms stopped after this t
  std::map<std::uint64_t, Quantities> memo_;

  void advance_to(std::uint64_t n) {
    if (n > kMaxSweepN) reject("", "checker: no method for n = " + std::to_string(n) + " with this gamma*beta");
    // In place on the endpoints: every factor is positive, so lower ends round down, upper up.
    // Each step uses outward roundings [c_lo, c_hi] of c_n: no rational arithmetic per step.
    mpfr_t f, t, c_lo, c_hi, nf, tt, tp;
    mpfr_inits2(p_, f, t, c_lo, c_hi, nf, tt, tp, nullptr);
    auto load = [&](const mpq_class& x) {
      mpfr_set_q(c_lo, x.get_mpq_t(), MPFR_RNDD);
      mpfr_set_q(c_hi, x.get_mpq_t(), MPFR_RNDU);
    };
    if (constant_) load(c_[0]);
    const Iv minus_2c(-2 * c_[0], p_);
    for (; n_ < n; ++n_) {
      if (!constant_) load(c(n_));
      mpfr_set_ui(nf, n_, MPFR_RNDN);  // exact
      mpfr_add(t, nf, c_lo, MPFR_RNDD);
      mpfr_div_ui(f, t, n_ + 1, MPFR_RNDD);
      mpfr_mul(a_.lo, a_.lo, f, MPFR_RNDD);
      mpfr_div_ui(f, t, n_, MPFR_RNDD);
      mpfr_sqr(f, f, MPFR_RNDD);
      mpfr_mul(u_.lo, u_.lo, f, MPFR_RNDD);
      mpfr_add_ui(u_.lo, u_.lo, 1, MPFR_RNDD);
      mpfr_add(t, nf, c_hi, MPFR_RNDU);
      mpfr_div_ui(f, t, n_ + 1, MPFR_RNDU);
      mpfr_mul(a_.hi, a_.hi, f, MPFR_RNDU);
      mpfr_div_ui(f, t, n_, MPFR_RNDU);
      mpfr_sqr(f, f, MPFR_RNDU);
      mpfr_mul(u_.hi, u_.hi, f, MPFR_RNDU);
      mpfr_add_ui(u_.hi, u_.hi, 1, MPFR_RNDU);
      if (constant_ && need_psum_ && !ps_stop_ && n_ + 1 <= exact_psum_limit()) {
        // Terms decrease: once kMaxSweepN (n_+1)^-2c < 2^-(p+16), the rest is bounded at query time.
        mpfr_set_ui(tt, static_cast<unsigned long>(n_ + 1), MPFR_RNDN);
        mpfr_pow(tp, tt, minus_2c.hi, MPFR_RNDU);
        mpfr_mul_ui(tp, tp, kMaxSweepN, MPFR_RNDU);
        if (mpfr_cmp_ui_2exp(tp, 1, -static_cast<mpfr_exp_t>(p_) - 16) < 0) ps_stop_ = n_;  // summed 1..n_
        else add_power(ps_, n_ + 1, minus_2c, tt, tp);
      }
    }
    mpfr_clears(f, t, c_lo, c_hi, nf, tt, tp, nullptr);
  }
  // sum_{t<=n} t^-2c: the terms summed, plus [0, (n - m) (m+1)^-2c] for those after a stop at m.
  // The power sum is summed term by term up to this t; beyond, the producer's sparse points use
  // its shorter head plus integral bounds, and so does this, from here (the tighter enclosure).
  std::uint64_t exact_psum_limit() const { return std::max(sweep_limit_, kHead); }
  Iv power_sum_to(std::uint64_t n) const {
    if (!ps_stop_ && n > exact_psum_limit()) {  // 1..B summed; x^-2c decreases, so the tail lies
      const std::uint64_t b = exact_psum_limit();  // between the integrals from B+1 and from B
      const Iv lower = integral(b + 1, n + 1, 2 * c_[0], p_), upper = integral(b, n, 2 * c_[0], p_);
      Iv sum = ps_;
      mpfr_add(sum.lo, sum.lo, lower.lo, MPFR_RNDD);
      mpfr_add(sum.hi, sum.hi, upper.hi, MPFR_RNDU);
      return sum;
    }
    if (!ps_stop_ || n <= *ps_stop_) return ps_;
    Iv sum = ps_;
    mpfr_t t;
    mpfr_init2(t, p_);
    mpfr_set_ui(t, static_cast<unsigned long>(*ps_stop_ + 1), MPFR_RNDN);
    const Iv minus_2c(-2 * c_[0], p_);
    mpfr_pow(t, t, minus_2c.hi, MPFR_RNDU);
    mpfr_mul_ui(t, t, static_cast<unsigned long>(n - *ps_stop_), MPFR_RNDU);
    mpfr_add(sum.hi, sum.hi, t, MPFR_RNDU);
    mpfr_clear(t);
    return sum;
  }
  // Gamma-function forms: lnGamma(1+c) = lnGamma(2+c) - ln(1+c) keeps lgamma on [2, inf).
  Quantities closed(std::uint64_t n, Quantities q) {
    const mpq_class& c = c_[0];
    const std::uint64_t head = kHead;
    const Iv N(Q(n), p_), C(c, p_), one(mpq_class(1), p_);
    const Iv lg1c = lgam(Iv(2 + c, p_)) - ln(Iv(1 + c, p_));
    q.alpha = ex(lgam(N + C + one) - ln(N + C) - lg1c - lgam(N + one));  // lnGamma(n+c) via n+c+1
    // S_n = R(n)^2/n^2 sum_m R(m)^-2, R(m) = Gamma(m+c)/Gamma(m), R(1) = Gamma(1+c).
    if (!head_sums_) {  // in place: r, 1/r^2 and the sums are positive
      Iv r = ex(lg1c), sum = one / (r * r), ps(mpq_class(1), p_);
      mpfr_t f, t, tt;
      mpfr_inits2(p_, f, t, tt, nullptr);
      const Iv minus_2c(-2 * c, p_);
      for (std::uint64_t m = 1; m < head; ++m) {
        const mpq_class ratio = (Q(m) + c) / Q(m);
        mpfr_set_q(f, ratio.get_mpq_t(), MPFR_RNDD);
        mpfr_mul(r.lo, r.lo, f, MPFR_RNDD);
        mpfr_set_q(f, ratio.get_mpq_t(), MPFR_RNDU);
        mpfr_mul(r.hi, r.hi, f, MPFR_RNDU);
        mpfr_sqr(t, r.hi, MPFR_RNDU);  // lower end of 1/r^2 from the upper end of r
        mpfr_ui_div(t, 1, t, MPFR_RNDD);
        mpfr_add(sum.lo, sum.lo, t, MPFR_RNDD);
        mpfr_sqr(t, r.lo, MPFR_RNDD);
        mpfr_ui_div(t, 1, t, MPFR_RNDU);
        mpfr_add(sum.hi, sum.hi, t, MPFR_RNDU);
        if (need_psum_) add_power(ps, m + 1, minus_2c, tt, t);
      }
      mpfr_clears(f, t, tt, nullptr);
      head_sums_.emplace(sum, ps);
    }
    const Iv &sum = head_sums_->first, &ps = head_sums_->second;
    Iv tail(p_), ptail(p_);
    {
      const Iv lower = integral(head + 1, n + 1, 2 * c, p_), upper = integral(head, n, 2 * c, p_);
      const Iv upper_w = upper * pw(Iv(1 + c / Q(head + 1), p_), 2 - 2 * c, p_);
      mpfr_set(tail.lo, lower.lo, MPFR_RNDD);
      mpfr_set(tail.hi, upper_w.hi, MPFR_RNDU);
      mpfr_set(ptail.lo, lower.lo, MPFR_RNDD);
      mpfr_set(ptail.hi, upper.hi, MPFR_RNDU);
    }
    const Iv lgn_c = lgam(N + C + one) - ln(N + C);
    const Iv rn = ex(lgn_c - (lgam(N + one) - ln(N)));
    q.s = rn * rn * (sum + tail) / (N * N);
    q.psum = ps + ptail;
    return q;
  }
};

// While alive, MPFR's widest exponent range: (n-1)^c and e^(2c) for large c stay finite.
struct WideExponents {
  mpfr_exp_t emin = mpfr_get_emin(), emax = mpfr_get_emax();
  WideExponents() { mpfr_set_emin(mpfr_get_emin_min()), mpfr_set_emax(mpfr_get_emax_max()); }
  ~WideExponents() { mpfr_set_emin(emin), mpfr_set_emax(emax); }
};

Rates& shared_rates(const std::vector<mpq_class>& c, bool constant, mpfr_prec_t p, std::uint64_t sweep_limit, bool need_psum) {
  static std::map<std::string, std::unique_ptr<Rates>> cache;
  std::string key = std::to_string(constant) + " " + std::to_string(p) + " " + std::to_string(sweep_limit) + " " + std::to_string(need_psum);
  for (const auto& x : c) key += " " + x.get_str();
  auto it = cache.find(key);
  if (it == cache.end()) {
    if (cache.size() >= 16) cache.clear();  // bounded memory over many directories
    it = cache.emplace(key, std::make_unique<Rates>(c, constant, p, sweep_limit, need_psum)).first;
  }
  return *it->second;
}

// Rule: endpoints are rationals P/Q with |P| and Q below 2^1104 (spec, "Endpoint size").
constexpr std::size_t kEndpointBits = 1104;
Interval bounded_interval(const Node& n, const std::string& ptr) {
  const Interval i = interval(n, ptr);
  for (const mpq_class* x : {&i.lo, &i.hi})
    if (mpz_sizeinbase(x->get_num_mpz_t(), 2) > kEndpointBits || mpz_sizeinbase(x->get_den_mpz_t(), 2) > kEndpointBits)
      reject(ptr, "an endpoint's numerator or denominator is not below 2^1104");
  return i;
}

// The sign of x * 2^-scale - y, exactly: by magnitudes first, so that no huge power of two
// is formed (y is within the endpoint bound).
int compare_scaled(const mpq_class& x, std::uint64_t scale, const mpq_class& y) {
  const int sx = sgn(x), sy = sgn(y);
  if (sx != sy || sx == 0) return sx > sy ? 1 : sx < sy ? -1 : 0;
  auto log2_about = [](const mpq_class& q) {  // log2 |q| lies within 1 of this
    return static_cast<long long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) - static_cast<long long>(mpz_sizeinbase(q.get_den_mpz_t(), 2));
  };
  const long long gap = log2_about(x) - static_cast<long long>(scale) - log2_about(y);
  if (gap >= 2) return sx;   // |x 2^-scale| > |y|
  if (gap <= -2) return -sx;  // |x 2^-scale| < |y|
  mpq_class t;
  mpq_div_2exp(t.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(scale));  // scale <= bits of x + 2212
  return cmp(t, y);
}

// Rule: the checker's enclosure (or exact value), times 2^-scale, lies inside the certificate's.
void inside(const Interval& cert, const Iv& own, std::uint64_t scale, const std::string& ptr) {
  Iv t(own.prec());
  mpfr_div_2ui(t.lo, own.lo, scale, MPFR_RNDD);
  mpfr_div_2ui(t.hi, own.hi, scale, MPFR_RNDU);
  if (!mpfr_number_p(t.lo) || !mpfr_number_p(t.hi) || mpfr_cmp_q(t.lo, cert.lo.get_mpq_t()) < 0 ||
      mpfr_cmp_q(t.hi, cert.hi.get_mpq_t()) > 0) {
    char* text = nullptr;
    mpfr_asprintf(&text, "[%.30Rg, %.30Rg]", t.lo, t.hi);
    const std::string shown = text ? text : "?";
    mpfr_free_str(text);
    reject(ptr, "does not contain the checker's enclosure " + shown + (scale ? " (scaled)" : ""));
  }
}
void inside(const Interval& cert, const mpq_class& exact, std::uint64_t scale, const std::string& ptr) {
  if (compare_scaled(exact, scale, cert.lo) < 0 || compare_scaled(exact, scale, cert.hi) > 0)
    reject(ptr, "does not contain the exact value " + show(exact).substr(0, 200) + (scale ? " times 2^-scale" : ""));
}

void check_verdict(const Node& row, const std::string& rp, const Interval& l, const Interval& r) {
  const std::string expected = l.hi <= r.lo ? "holds" : l.lo > r.hi ? "violated" : "undecided";
  if (str(at(row, rp, "verdict"), child(rp, "verdict")) != expected) reject(child(rp, "verdict"), "the enclosures give " + expected);
}

void verify_lemma2(const Node& doc, mpfr_prec_t p) {
  const auto& rows = at(doc, "", "rows").items;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string rp = child("/rows", i);
    expect_keys(rows[i], rp, {"a", "b", "part", "lhs", "rhs", "verdict"});
    const std::uint64_t a = index(at(rows[i], rp, "a"), child(rp, "a"), 1ull << 40);
    const std::uint64_t b = index(at(rows[i], rp, "b"), child(rp, "b"), 1ull << 40);
    if (a < 1 || b < a) reject(rp, "needs 1 <= a <= b");
    const Interval l = bounded_interval(at(rows[i], rp, "lhs"), child(rp, "lhs")), r = bounded_interval(at(rows[i], rp, "rhs"), child(rp, "rhs"));
    const std::string& part = str(at(rows[i], rp, "part"), child(rp, "part"));
    if (part == "hypothesis") {
      if (!(l == Interval{Q(a), Q(a)}) || !(r == Interval{Q(b) - 1, Q(b) - 1})) reject(rp, "the hypothesis a < b is a <= b - 1");
    } else if (part == "conclusion") {
      if (b - a <= 100000) {
        Iv sum(mpq_class(0), p);
        mpq_class exact = 0;
        for (std::uint64_t k = a; k <= b; ++k) (b - a <= 200 ? (void)(exact += 1 / Q(k)) : (void)(sum = sum + Iv(1 / Q(k), p)));
        if (b - a <= 200) inside(l, exact, 0, child(rp, "lhs"));
        else inside(l, sum, 0, child(rp, "lhs"));
      } else {  // H_b - H_{a-1}, H_m in ln m + gamma + 1/(2m) - 1/(12m^2) + (0, 1/(120 m^4))
        auto H = [&](std::uint64_t m) {
          Iv g(p);
          mpfr_const_euler(g.lo, MPFR_RNDD);
          mpfr_const_euler(g.hi, MPFR_RNDU);
          const mpq_class M = Q(m);
          Iv rem(p);
          mpfr_set_q(rem.hi, mpq_class(1 / (120 * M * M * M * M)).get_mpq_t(), MPFR_RNDU);
          return ln(Iv(M, p)) + g + Iv(1 / (2 * M) - 1 / (12 * M * M), p) + rem;
        };
        inside(l, a == 1 ? H(b) : H(b) - H(a - 1), 0, child(rp, "lhs"));
      }
      if (a == b) inside(r, mpq_class(1 / Q(a)), 0, child(rp, "rhs"));
      else inside(r, Iv(1 / Q(a), p) + ln(Iv(Q(b), p)) - ln(Iv(Q(a), p)), 0, child(rp, "rhs"));
    } else {
      reject(child(rp, "part"), "expected hypothesis or conclusion");
    }
    check_verdict(rows[i], rp, l, r);
  }
}

}  // namespace

bool is_rates_theorem(const std::string& t) {
  return t == "thm1" || t == "thm2" || t == "thm3" || t == "corollary" || t == "lemma2";
}

void verify_rates(const Node& doc, const PairFile* pair) {
  const WideExponents wide;
  const std::string& theorem = str(at(doc, "", "theorem"), "/theorem");
  const Node& params = at(doc, "", "params");
  const std::string& form = str(at(params, "/params", "form"), "/params/form");
  const mpfr_prec_t p = static_cast<mpfr_prec_t>(index(at(doc, "", "precision_bits"), "/precision_bits", 100001)) + 32;
  if (theorem == "lemma2") return verify_lemma2(doc, p);
  const std::string& ratio = str(at(params, "/params", "gamma_beta"), "/params/gamma_beta");
  std::vector<mpq_class> cs;
  const bool constant = ratio != "sequence";
  if (constant) cs.push_back(rational(at(params, "/params", "gamma_beta"), "/params/gamma_beta"));
  else
    for (std::size_t i = 0; i < at(params, "/params", "c_sequence").items.size(); ++i)
      cs.push_back(rational(at(params, "/params", "c_sequence").items[i], child("/params/c_sequence", i)));
  for (const auto& x : cs)
    if (x < 0) reject("/params/gamma_beta", "gamma*beta must be >= 0");
  if (const Node* b = find(params, "beta_star")) {  // written by ttql-certify PAIR.json
    if (!pair) malformed("", "this certificate needs the MDP pair: pass --mdp PAIR.json");
    const std::string& origin = str(*b, "/params/beta_star");
    if (origin == "1" && cs[0] != pair->target.gamma) reject("/params/gamma_beta", "beta* = 1 means c = the target's gamma");
    if (origin != "1" && origin != "delta/mne(0)" && origin != "given") reject("/params/beta_star", "unknown origin");
  }
  const mpq_class& c = cs[0];
  const auto& rows = at(doc, "", "rows").items;
  const auto& outside = at(doc, "", "outside_domain").items;
  const bool integer_2c = mpq_class(2 * c).get_den() == 1;  // (n-2)^(2c) is then defined at n = 1
  Rates& rates = shared_rates(cs, constant, p, std::max<std::uint64_t>(1000, 10 * (rows.size() + outside.size())), form == "intermediate");
  std::uint64_t previous_n = 0;
  for (std::size_t i = 0; i < outside.size(); ++i) {
    const std::uint64_t n = index(outside[i], child("/outside_domain", i), 1ull << 40);
    const bool undefined = n == 1 && form == "intermediate" && !integer_2c;  // (-1)^(2c): a real power
    if (!undefined) reject(child("/outside_domain", i), "the formula is defined at this n");
  }
  const Iv C(c, p), one(mpq_class(1), p), e2c = ex(Iv(2 * c, p));
  const Iv C1 = Iv(1 + c, p) * ex((Iv(mpq_class(1, 2), p) - ln(Iv(mpq_class(2), p))) * C);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string rp = child("/rows", i);
    const Node& row = rows[i];
    expect_keys(row, rp, {"n", "lhs", "rhs", "verdict"}, {"scale", "terms"});
    const std::uint64_t n = index(at(row, rp, "n"), child(rp, "n"), 1ull << 40);
    if (n < 1) reject(child(rp, "n"), "n >= 1");
    if (n < previous_n) reject("/rows", "rows must be in increasing n");
    previous_n = n;
    // lhs and rhs enclose the two sides times 2^-scale (a positive factor: the verdict is the same).
    const std::uint64_t scale = find(row, "scale") ? index(at(row, rp, "scale"), child(rp, "scale"), 1ull << 62) : 0;
    const Interval l = bounded_interval(at(row, rp, "lhs"), child(rp, "lhs")), r = bounded_interval(at(row, rp, "rhs"), child(rp, "rhs"));
    const Quantities q = rates.at(n);
    const Iv N(Q(n), p);
    auto lhs_is = [&](const Iv& own, const mpq_class& exact) {
      if (q.exact) inside(l, exact, scale, child(rp, "lhs"));
      else inside(l, own, scale, child(rp, "lhs"));
    };
    auto rhs_is = [&](const Iv& own) {
      if (c == 0 && constant) inside(r, mpq_class(1 / Q(n)), scale, child(rp, "rhs"));
      else inside(r, own, scale, child(rp, "rhs"));
    };
    // (n-2)^e, at n = 1 the integer power (-1)^e (e = 2c, an integer there).
    auto base_power = [&](const mpq_class& e) {
      return n >= 2 ? pw(Iv(Q(n - 2), p), e, p) : Iv(mpq_class(mpz_even_p(e.get_num_mpz_t()) ? 1 : -1), p);
    };
    const Iv S = q.exact ? Iv(q.s_q, p) : q.s;
    if (theorem == "thm3" && form == "middle") {
      lhs_is(q.alpha, q.alpha_q);
      rhs_is(pw(Iv(Q(n - 1), p), c, p) / N * C1);
    } else if (theorem == "thm3" && form == "final") {
      lhs_is(q.alpha, q.alpha_q);
      rhs_is(C1 / pw(N, 1 - c, p));
    } else if (theorem == "thm2" && (form == "printed" || form == "intermediate")) {
      if (n == 1 && form == "intermediate" && !integer_2c) reject(child(rp, "n"), "outside the formula's domain");
      lhs_is(q.s, q.s_q);
      if (form == "intermediate") rhs_is(base_power(2 * c) / (N * N) * e2c * q.psum);
      else if (c == mpq_class(1, 2)) rhs_is(Iv(Q(n) - 2, p) / (N * N) * e2c * (one + ln(N)));
      else rhs_is(e2c / pw(N, 2 - 2 * c, p) * ((pw(N, 1 - 2 * c, p) - one) / Iv(1 - 2 * c, p) + one));
    } else if (theorem == "corollary" && form == "constant") {
      if (c < mpq_class(1, 2)) {
        if (q.exact) inside(l, mpq_class(Q(n) * q.s_q), scale, child(rp, "lhs"));
        else inside(l, N * S, scale, child(rp, "lhs"));
        if (c == 0) inside(r, mpq_class(1), scale, child(rp, "rhs"));
        else inside(r, e2c / Iv(1 - 2 * c, p), scale, child(rp, "rhs"));
      } else if (c == mpq_class(1, 2)) {
        inside(l, N * S / (one + ln(N)), scale, child(rp, "lhs"));
        inside(r, ex(one), scale, child(rp, "rhs"));
      } else {
        inside(l, pw(N, 2 - 2 * c, p) * S, scale, child(rp, "lhs"));
        inside(r, e2c * Iv(2 * c / (2 * c - 1), p), scale, child(rp, "rhs"));
      }
    } else if (theorem == "thm1" && form == "rhs") {
      const mpq_class e1 = rational(at(params, "/params", "e1"), "/params/e1");
      const mpq_class delta = rational(at(params, "/params", "delta"), "/params/delta");
      if (e1 < 0 || delta <= 0 || delta >= 1) reject("/params", "needs e1 >= 0 and 0 < delta < 1");
      const Iv A = q.exact ? Iv(q.alpha_q, p) : q.alpha;
      const Iv own = A * Iv(e1, p) + up(ln(Iv(1 / delta, p)) * S / Iv(mpq_class(2), p), mpfr_sqrt);
      inside(l, own, scale, child(rp, "lhs"));
      if (!(l == r)) reject(child(rp, "rhs"), "an enclosure row has rhs = lhs");
      if (str(at(row, rp, "verdict"), child(rp, "verdict")) != "value") reject(child(rp, "verdict"), "an enclosure is a value");
      continue;
    } else {
      reject("/params/form", "unknown theorem/form " + theorem + "/" + form);
    }
    check_verdict(row, rp, l, r);
  }
}

}  // namespace chk
