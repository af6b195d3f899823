// Rules 7-9 on the common case, exactly in 128-bit integers rather than GMP: no rounding, every
// operation checked by __builtin_*_overflow. What does not fit, or fails, hands the check to the
// rational path (verify_qstar.cpp, sup_distance), which alone rejects, with its messages and limits.
#include <algorithm>
#include <numeric>

#include "qstar_rows.hpp"

namespace chk {
namespace {
bool mul(i128 a, i128 b, i128& out) { return !__builtin_mul_overflow(a, b, &out); }
bool add(i128 a, i128 b, i128& out) { return !__builtin_add_overflow(a, b, &out); }
mpz_class big(i128 v) {
  const unsigned __int128 u = v < 0 ? -static_cast<unsigned __int128>(v) : static_cast<unsigned __int128>(v);
  mpz_class z(static_cast<unsigned long>(u >> 64));
  z = (z << 64) + static_cast<unsigned long>(u);
  return v < 0 ? mpz_class(-z) : z;
}
}  // namespace

namespace {
// A multiple of D and of every endpoint's denominator, below 2^125; nullopt if there is none
// such or an endpoint is not inline.
std::optional<i128> denominator(const QGrid& g, std::optional<i128> D) {
  std::uint64_t seen = 0;  // a denominator D is known to be a multiple of (most repeat)
  for (const Rationals* side : {&g.lo, &g.hi})
    for (std::size_t i = 0; D && i < g.size(); ++i) {
      const auto x = side->small(i);
      if (!x) return std::nullopt;
      if (x->den == seen) continue;
      const std::uint64_t rest = static_cast<std::uint64_t>(*D % x->den);  // lcm(D, den) = D den / gcd(rest, den)
      if (rest && !mul(*D, static_cast<i128>(x->den / std::gcd(rest, x->den)), *D)) return std::nullopt;
      seen = x->den;
    }
  return D && !(*D >> 125) ? D : std::nullopt;  // 2D fits, and 2D times a 64-bit word is checked
}
struct Scaler {  // x D for the inline x of a grid D is a multiple of, keeping D / den for the last den
  i128 D, scale = 0;
  std::uint64_t den = 0;
  bool operator()(const Rationals& r, std::size_t i, i128& out) {
    const SmallRational x = *r.small(i);
    if (x.den != den) den = x.den, scale = D / den;
    return mul(x.num, scale, out);
  }
};
}  // namespace

std::optional<Scaled> scaled(const QGrid& g, i128 D0) {
  const auto D = denominator(g, D0);
  if (!D) return std::nullopt;
  Scaled out{*D, std::vector<i128>(g.size()), std::vector<i128>(g.size())};
  Scaler lo{*D}, hi{*D};
  for (std::size_t i = 0; i < g.size(); ++i)
    if (i128 t; !lo(g.lo, i, out.L[i]) || !hi(g.hi, i, out.H[i]) || !add(out.L[i], out.H[i], t) ||
                __builtin_sub_overflow(out.H[i], out.L[i], &t))
      return std::nullopt;
  return out;
}

std::optional<bool> equal_over(i128 x, i128 D, const mpq_class& w) {
  i128 a, b;
  if (!mpz_fits_slong_p(w.get_num_mpz_t()) || !mpz_fits_slong_p(w.get_den_mpz_t()) ||
      !mul(x, mpz_get_si(w.get_den_mpz_t()), a) || !mul(D, mpz_get_si(w.get_num_mpz_t()), b))
    return std::nullopt;
  return a == b;
}

// Over the integers bellman_residuals uses, with 2D for its D.
bool residuals_within(MdpRef m, const Scaled& c, const mpq_class& eps) {
  const Mdp& P = m.transitions;
  std::size_t bits = 0;  // bellman_residuals' limit on its D, which divides 2D, is its to apply
  for (i128 d = 2 * c.D; d; d >>= 1) ++bits;
  std::vector<i128> Q(c.L.size());  // the centres over 2D
  for (std::size_t i = 0; i < Q.size(); ++i) Q[i] = c.L[i] + c.H[i];
  for (const mpq_class* x : {&m.gamma, &eps})
    if (!mpz_fits_slong_p(x->get_num_mpz_t()) || !mpz_fits_slong_p(x->get_den_mpz_t())) return false;
  const i128 gn = mpz_get_si(m.gamma.get_num_mpz_t()), gd = mpz_get_si(m.gamma.get_den_mpz_t()),
             en = mpz_get_si(eps.get_num_mpz_t()), ed = mpz_get_si(eps.get_den_mpz_t());
  if (bits * Q.size() > (std::size_t{1} << 30)) return false;
  std::vector<i128> V(P.S);  // max_a Q(s, a)
  for (std::size_t s = 0; s < P.S; ++s) V[s] = *std::max_element(&Q[s * P.A], &Q[s * P.A] + P.A);
  for (std::size_t i = 0; i < Q.size(); ++i) {
    std::uint64_t B = 1;  // the row's common denominator
    for (std::uint64_t k = P.row_start[i]; k < P.row_start[i + 1]; ++k) {
      const auto p = P.p.small(k);
      if (!p || (B % p->den && __builtin_mul_overflow(B, p->den / std::gcd(B % p->den, p->den), &B))) return false;
    }
    i128 E = 0, t, u, num, den;  // E = sum (B P) V; each product of two 64-bit words fits
    for (std::uint64_t k = P.row_start[i]; k < P.row_start[i + 1]; ++k) {
      const SmallRational p = *P.p.small(k);
      if (!mul(static_cast<i128>(B / p.den) * p.num, V[P.col[k]], t) || !add(E, t, E)) return false;
    }
    // num = rn gd B 2D + rd gn E - rd gd B Q over den = rd gd B 2D; then |num| ed <= en den
    const auto r = m.r.small(i);
    if (!r || !mul(r->num * gd, B, t) || !mul(t, 2 * c.D, num) || !mul(r->den * gn, E, t) || !add(num, t, num) ||
        !mul(r->den * gd, B, u) || !mul(u, 2 * c.D, den) || !mul(u, Q[i], t) || __builtin_sub_overflow(num, t, &num) ||
        !mul(num, num < 0 ? -ed : ed, t) || !mul(den, en, u) || t > u)
      return false;
  }
  return true;
}

// Over one D: lo = max(0, a.L - b.H, b.L - a.H), hi = max(a.H - b.L, b.H - a.L), the first i at hi.
std::optional<std::pair<Interval, std::size_t>> sup_distance128(const QGrid& a, const QGrid& b) {
  const auto D = denominator(a, denominator(b, 1));  // each grid's entries scaled on the fly
  if (!D || a.size() != b.size()) return std::nullopt;
  Scaler al{*D}, ah{*D}, bl{*D}, bh{*D};
  i128 lo = 0, hi = 0, xl, xh, yl, yh, t, u;
  std::size_t arg = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!al(a.lo, i, xl) || !ah(a.hi, i, xh) || !bl(b.lo, i, yl) || !bh(b.hi, i, yh) ||
        __builtin_sub_overflow(xl, yh, &t) || __builtin_sub_overflow(yl, xh, &u))
      return std::nullopt;
    lo = std::max({lo, t, u});
    if (__builtin_sub_overflow(xh, yl, &t) || __builtin_sub_overflow(yh, xl, &u)) return std::nullopt;
    if (std::max(t, u) > hi) hi = std::max(t, u), arg = i;
  }
  Interval d{mpq_class(big(lo), big(*D)), mpq_class(big(hi), big(*D))};
  d.lo.canonicalize(), d.hi.canonicalize();
  return std::pair{d, arg};
}

}  // namespace chk
