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

std::optional<Scaled> scaled(const QGrid& g, i128 D0) {
  Scaled out{D0, {}, {}};
  std::uint64_t seen = 0;  // a denominator D is known to be a multiple of (most repeat)
  for (const Rationals* side : {&g.lo, &g.hi})
    for (std::size_t i = 0; i < g.size(); ++i) {
      const auto x = side->small(i);
      if (!x) return std::nullopt;
      if (x->den == seen) continue;
      const std::uint64_t rest = static_cast<std::uint64_t>(out.D % x->den);  // lcm(D, den) = D den / gcd(rest, den)
      if (rest && !mul(out.D, static_cast<i128>(x->den / std::gcd(rest, x->den)), out.D)) return std::nullopt;
      seen = x->den;
    }
  if (out.D >> 125) return std::nullopt;  // 2D fits, and 2D times a 64-bit word is checked
  out.L.resize(g.size()), out.H.resize(g.size());
  std::uint64_t den = 0;
  i128 scale = 0, t;  // D / den
  auto at = [&](SmallRational x, i128& y) {
    if (x.den != den) den = x.den, scale = out.D / den;
    return mul(x.num, scale, y);
  };
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!at(*g.lo.small(i), out.L[i]) || !at(*g.hi.small(i), out.H[i]) || !add(out.L[i], out.H[i], t) ||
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
  std::optional<Scaled> x = scaled(a), y = x ? scaled(b, x->D) : std::nullopt;
  if (y && y->D != x->D) x = scaled(a, y->D);
  if (!x || !y || x->D != y->D || a.size() != b.size()) return std::nullopt;
  i128 lo = 0, hi = 0, t, u;
  std::size_t arg = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (__builtin_sub_overflow(x->L[i], y->H[i], &t) || __builtin_sub_overflow(y->L[i], x->H[i], &u)) return std::nullopt;
    lo = std::max({lo, t, u});
    if (__builtin_sub_overflow(x->H[i], y->L[i], &t) || __builtin_sub_overflow(y->H[i], x->L[i], &u)) return std::nullopt;
    if (std::max(t, u) > hi) hi = std::max(t, u), arg = i;
  }
  Interval d{mpq_class(big(lo), big(x->D)), mpq_class(big(hi), big(x->D))};
  d.lo.canonicalize(), d.hi.canonicalize();
  return std::pair{d, arg};
}

}  // namespace chk
