// --rerun: a Theorem 1 audit's counts re-derived by re-simulating every run with this file's
// own sampler, exact Q* solver and bound arithmetic, written from the bit-for-bit
// specification in docs/certificate-spec.md ("Re-simulating an audit"), not from the
// producer's code. It is not part of the core checker's line budget.
#include <mpfr.h>

#include <algorithm>
#include <bit>
#include <cfenv>
#include <cmath>
#include <stdexcept>

#include "checker.hpp"
#include "limits.hpp"

namespace chk {

// Only the re-simulation (and its exact solve) takes rows as copies: it is defined here.
std::vector<std::pair<std::size_t, mpq_class>> Mdp::row(std::size_t i) const {
  std::vector<std::pair<std::size_t, mpq_class>> out;
  for (std::uint64_t k = row_start[i]; k < row_start[i + 1]; ++k) out.emplace_back(col[k], p[k]);
  return out;
}

namespace {

// x rounded to a double in direction dir (RNDN, RNDD, RNDU): one IEEE division, correctly
// rounded, when numerator and denominator have at most 53 bits; else MPFR at 53 bits.
double to_double(const mpq_class& x, mpfr_rnd_t dir) {
  if (mpz_sizeinbase(x.get_num_mpz_t(), 2) <= 53 && mpz_sizeinbase(x.get_den_mpz_t(), 2) <= 53) {
    const int saved = std::fegetround();
    std::fesetround(dir == MPFR_RNDN ? FE_TONEAREST : dir == MPFR_RNDD ? FE_DOWNWARD : FE_UPWARD);
    const double r = mpz_get_d(x.get_num_mpz_t()) / mpz_get_d(x.get_den_mpz_t());
    std::fesetround(saved);
    return r;
  }
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, x.get_mpq_t(), dir);
  const double d = mpfr_get_d(f, dir);
  mpfr_clear(f);
  return d;
}

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Xoshiro256 {  // xoshiro256** (Blackman and Vigna), its state from four splitmix64 outputs
 public:
  explicit Xoshiro256(std::uint64_t seed) {
    for (auto& w : s_) w = splitmix64(seed);
  }
  std::uint64_t next() {
    const std::uint64_t result = std::rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
    s_[2] ^= s_[0], s_[3] ^= s_[1], s_[1] ^= s_[2], s_[0] ^= s_[3], s_[2] ^= t;
    s_[3] = std::rotl(s_[3], 45);
    return result;
  }

 private:
  std::uint64_t s_[4];
};

// The target as the runs see it: doubles rounded to nearest, and per row an alias table.
// A ragged target's aliases (a >= k(s); docs/certificate-spec.md, "Ragged pairs") take no
// part in a run: real(sa) is false for them.
struct Model {
  std::size_t S, A;
  std::vector<std::uint32_t> k;
  double gamma;
  std::vector<double> r;
  struct Row {
    std::vector<std::uint32_t> next, alias;
    std::vector<double> prob, keep;
  };
  std::vector<Row> rows;

  explicit Model(const Mdp& m) : S(m.S), A(m.A), k(m.k), gamma(to_double(m.gamma, MPFR_RNDN)) {
    for (std::size_t i = 0; i < m.r.size(); ++i) r.push_back(to_double(m.r[i], MPFR_RNDN));
    for (std::size_t i = 0; i + 1 < m.row_start.size(); ++i) {
      const auto entries = m.row(i);
      Row row;
      const std::size_t k = entries.size();
      std::vector<double> scaled;
      for (const auto& [j, p] : entries) {
        row.next.push_back(static_cast<std::uint32_t>(j));
        row.prob.push_back(to_double(p, MPFR_RNDN));
        scaled.push_back(row.prob.back() * static_cast<double>(k));
      }
      row.keep.assign(k, 1.0);
      row.alias = row.next;
      std::vector<std::size_t> small, large;  // Vose: columns below 1 topped up from those above
      for (std::size_t j = 0; j < k; ++j) (scaled[j] < 1.0 ? small : large).push_back(j);
      while (!small.empty() && !large.empty()) {
        const std::size_t l = small.back(), g = large.back();
        small.pop_back();
        row.keep[l] = scaled[l];
        row.alias[l] = row.next[g];
        scaled[g] = (scaled[g] + scaled[l]) - 1.0;
        if (scaled[g] < 1.0) large.pop_back(), small.push_back(g);
      }
      rows.push_back(std::move(row));  // columns left over keep probability 1
    }
  }
  std::uint32_t sample(std::size_t sa, Xoshiro256& rng) const {
    const Row& row = rows[sa];
    const auto j = static_cast<std::size_t>((static_cast<unsigned __int128>(rng.next()) * row.next.size()) >> 64);
    const double u = static_cast<double>(rng.next() >> 11) * 0x1.0p-53;
    return u < row.keep[j] ? row.next[j] : row.alias[j];
  }
  std::size_t choices(std::size_t s) const { return k.empty() ? A : k[s]; }
  bool real(std::size_t sa) const { return sa % A < choices(sa / A); }
  std::vector<double> values(const std::vector<double>& q) const {
    std::vector<double> v(S);
    for (std::size_t s = 0; s < S; ++s) v[s] = *std::max_element(q.begin() + s * A, q.begin() + s * A + choices(s));
    return v;
  }
  double mnbe(const std::vector<double>& q) const {  // rounded to nearest
    const std::vector<double> v = values(q);
    double worst = 0;
    for (std::size_t sa = 0; sa < S * A; ++sa) {
      if (!real(sa)) continue;
      double e = 0;
      for (std::size_t k = 0; k < rows[sa].next.size(); ++k) e += rows[sa].prob[k] * v[rows[sa].next[k]];
      worst = std::max(worst, std::fabs(q[sa] - (r[sa] + gamma * e)));
    }
    return worst;
  }
};

// Q* of m, exactly: double value iteration proposes a policy, exact policy iteration
// (Gaussian elimination in rationals) improves it to the optimum, and T Q* = Q* is confirmed.
std::vector<mpq_class> exact_qstar(const Mdp& m) {
  const std::size_t S = m.S, A = m.A;
  const Model d(m);
  std::vector<double> v(S, 0), q(S * A);
  for (int it = 0; it < 100000; ++it) {
    double change = 0, size = 0;
    for (std::size_t i = 0; i < S * A; ++i) {
      double e = 0;
      for (std::size_t k = 0; k < d.rows[i].next.size(); ++k) e += d.rows[i].prob[k] * v[d.rows[i].next[k]];
      q[i] = d.r[i] + d.gamma * e;
    }
    const std::vector<double> w = d.values(q);
    for (std::size_t s = 0; s < S; ++s)
      change = std::max(change, std::fabs(w[s] - v[s])), size = std::max(size, std::fabs(w[s]));
    v = w;
    if (change <= 1e-13 * (1 + size)) break;
  }
  std::vector<std::size_t> policy(S);
  for (std::size_t s = 0; s < S; ++s)
    policy[s] = std::max_element(q.begin() + s * A, q.begin() + (s + 1) * A) - (q.begin() + s * A);
  std::vector<mpq_class> Q(S * A);
  for (bool improved = true; improved;) {
    std::vector<mpq_class> M(S * S), x(S);  // (I - gamma P_pi) x = r_pi
    for (std::size_t s = 0; s < S; ++s) {
      const std::size_t i = s * A + policy[s];
      M[s * S + s] = 1;
      for (const auto& [j, p] : m.row(i)) M[s * S + j] -= m.gamma * p;
      x[s] = m.r[i];
    }
    for (std::size_t c = 0; c < S; ++c) {  // nonsingular: I - gamma P with gamma < 1
      std::size_t piv = c;
      while (M[piv * S + c] == 0) ++piv;
      for (std::size_t k = 0; k < S; ++k) std::swap(M[c * S + k], M[piv * S + k]);
      std::swap(x[c], x[piv]);
      for (std::size_t r = 0; r < S; ++r) {
        if (r == c || M[r * S + c] == 0) continue;
        const mpq_class f = M[r * S + c] / M[c * S + c];
        for (std::size_t k = c; k < S; ++k) M[r * S + k] -= f * M[c * S + k];
        x[r] -= f * x[c];
      }
    }
    for (std::size_t s = 0; s < S; ++s) x[s] /= M[s * S + s];
    for (std::size_t i = 0; i < S * A; ++i) {
      mpq_class e = 0;
      for (const auto& [j, p] : m.row(i)) e += p * x[j];
      Q[i] = m.r[i] + m.gamma * e;
    }
    improved = false;
    for (std::size_t s = 0; s < S; ++s)
      for (std::size_t a = 0; a < A; ++a)
        if (Q[s * A + a] > Q[s * A + policy[s]]) policy[s] = a, improved = true;
  }
  bellman_residuals({m, m.r, m.gamma, m.r_norm}, Q, "", [](std::size_t, const mpz_class& num, const mpz_class&) {
    if (num != 0) throw std::logic_error("rerun: exact policy iteration did not reach a fixed point");
  });
  return Q;
}

struct Bounds {
  double lo, hi;
};
// Inside FE_UPWARD, as the specification's bound arithmetic: x + y, x * y, x / y rounded up,
// and -((-x) op y) rounded down.
double add_dn(double x, double y) { return -((-x) + (-y)); }
double mul_dn(double x, double y) { return -((-x) * y); }
double div_dn(double x, double y) { return -((-x) / y); }
double next_down(double x) { return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) - 1); }  // x > 0

// E = MNE(q) = max |q - Q*| over the real (s, a), bounded from Q* in [lo, hi], rounded
// outward (inside FE_UPWARD).
Bounds error_bounds(const Model& m, const std::vector<double>& q, const std::vector<double>& lo, const std::vector<double>& hi) {
  Bounds e{0, 0};
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!m.real(i)) continue;
    e.hi = std::max(e.hi, std::max(q[i] - lo[i], hi[i] - q[i]));
    e.lo = std::max(e.lo, std::max({-(hi[i] - q[i]), -(q[i] - lo[i]), 0.0}));
  }
  return e;
}

// alpha_n and S_n at c = gamma by the 128-bit MPFR recurrence of the specification, rounded
// outward to doubles, at each n of the grid.
std::vector<std::pair<Bounds, Bounds>> mpfr_alpha_s(const mpq_class& c, const std::vector<std::uint64_t>& grid) {
  mpfr_t a_lo, a_hi, u_lo, u_hi, f_lo, f_hi, t;
  mpfr_ptr all[] = {a_lo, a_hi, u_lo, u_hi, f_lo, f_hi, t};
  for (mpfr_ptr x : all) mpfr_init2(x, 128), mpfr_set_ui(x, 1, MPFR_RNDN);
  std::vector<std::pair<Bounds, Bounds>> out;
  for (std::uint64_t n = 1; out.size() < grid.size(); ++n) {
    if (grid[out.size()] == n) {
      mpfr_set_ui(t, static_cast<unsigned long>(n), MPFR_RNDN);
      mpfr_sqr(f_lo, t, MPFR_RNDU);
      mpfr_sqr(f_hi, t, MPFR_RNDD);
      mpfr_div(f_lo, u_lo, f_lo, MPFR_RNDD);
      mpfr_div(f_hi, u_hi, f_hi, MPFR_RNDU);
      out.push_back({{mpfr_get_d(a_lo, MPFR_RNDD), mpfr_get_d(a_hi, MPFR_RNDU)},
                     {mpfr_get_d(f_lo, MPFR_RNDD), mpfr_get_d(f_hi, MPFR_RNDU)}});
      if (out.size() == grid.size()) break;
    }
    const mpq_class N(mpz_class(static_cast<unsigned long>(n))), ratio = (N + c) / N, step = (N + c) / (N + 1);
    mpfr_set_q(t, step.get_mpq_t(), MPFR_RNDD);
    mpfr_mul(a_lo, a_lo, t, MPFR_RNDD);
    mpfr_set_q(t, step.get_mpq_t(), MPFR_RNDU);
    mpfr_mul(a_hi, a_hi, t, MPFR_RNDU);
    mpfr_set_q(f_lo, ratio.get_mpq_t(), MPFR_RNDD);
    mpfr_sqr(f_lo, f_lo, MPFR_RNDD);
    mpfr_mul(u_lo, u_lo, f_lo, MPFR_RNDD);
    mpfr_add_ui(u_lo, u_lo, 1, MPFR_RNDD);
    mpfr_set_q(f_hi, ratio.get_mpq_t(), MPFR_RNDU);
    mpfr_sqr(f_hi, f_hi, MPFR_RNDU);
    mpfr_mul(u_hi, u_hi, f_hi, MPFR_RNDU);
    mpfr_add_ui(u_hi, u_hi, 1, MPFR_RNDU);
  }
  for (mpfr_ptr x : all) mpfr_clear(x);
  return out;
}

struct Counts {
  std::uint64_t holds = 0, hypothesis_undecided = 0, violations[2] = {0, 0}, undecided[2] = {0, 0};
};

// ln(x) rounded down and up to doubles, from MPFR at 128 bits.
Bounds log_bounds(const mpq_class& x) {
  Bounds out;
  mpfr_t a, y;
  mpfr_inits2(128, a, y, nullptr);
  mpfr_set_q(a, x.get_mpq_t(), MPFR_RNDD);
  mpfr_log(y, a, MPFR_RNDD);
  out.lo = mpfr_get_d(y, MPFR_RNDD);
  mpfr_set_q(a, x.get_mpq_t(), MPFR_RNDU);
  mpfr_log(y, a, MPFR_RNDU);
  out.hi = mpfr_get_d(y, MPFR_RNDU);
  mpfr_clears(a, y, nullptr);
  return out;
}

}  // namespace

void rerun_audit(const Node& doc, const PairFile& pair) {
  const Node& params = at(doc, "", "params");
  const Mdp& target = pair.target;
  if (target.S > 100)
    unchecked(
        "--rerun: the producer solves a target of more than 100 states in doubles, which a checker cannot repeat");
  const std::string &rule = str_at(params, "", "rule"), &step = str_at(params, "", "step_size"),
                    &q0_text = str_at(params, "", "q0");
  const std::uint64_t runs = index(at(params, "", "runs"), "", kMaxRuns + 1),
                      seed = std::stoull(at(params, "", "seed").text);
  std::vector<std::uint64_t> grid;
  for (const Node& n : at(params, "", "n").items) grid.push_back(std::stoull(n.text));
  const std::uint64_t N = grid.back();
  if (static_cast<double>(runs) * static_cast<double>(N) * static_cast<double>(target.S * target.A + 16) >
      kMaxRerunWork)
    beyond_limit("/params", "--rerun simulates at most 10^9 runs x n x (|S||A| + 16) updates");

  const Model model(target);
  const std::vector<mpq_class> qstar = exact_qstar(target);
  std::vector<double> lo, hi, q0(qstar.size());
  for (const auto& x : qstar) lo.push_back(to_double(x, MPFR_RNDD)), hi.push_back(to_double(x, MPFR_RNDU));
  const mpq_class q0_value = q0_text == "qstar" ? mpq_class(0) : rational(at(params, "", "q0"), "");
  for (std::size_t i = 0; i < q0.size(); ++i) q0[i] = to_double(q0_text == "qstar" ? qstar[i] : q0_value, MPFR_RNDN);
  const bool transfer = rule != "q-learning";
  std::vector<double> q_source, v_source;
  Bounds source_error{0, 0};
  double mnbe_source = 0;
  if (transfer) {
    for (const auto& x : exact_qstar(pair.source)) q_source.push_back(to_double(x, MPFR_RNDN));
    v_source = model.values(q_source);
    mnbe_source = model.mnbe(q_source);
    std::fesetround(FE_UPWARD);
    source_error = error_bounds(model, q_source, lo, hi);
    std::fesetround(FE_TONEAREST);
  }
  const Bounds gamma{to_double(target.gamma, MPFR_RNDD), to_double(target.gamma, MPFR_RNDU)};
  // The corrected bound's constants: |S||A| and the range gamma (r_max - r_min) / (1 - gamma).
  const auto [r_min, r_max] = min_max(target.r);
  const mpq_class range = target.gamma * (r_max - r_min) / (1 - target.gamma);
  const std::uint64_t pairs = target.real_pairs();
  if (std::stoull(at(params, "", "pairs").text) != pairs)
    reject("/params/pairs", "the target has |S||A| = " + std::to_string(pairs) + " real (s, a) pairs");
  if (rational(at(params, "", "range"), "") != range)
    reject("/params/range", "the target's gamma (r_max - r_min) / (1 - gamma) is " + range.get_str());
  // Rules and step sizes the producer has but this re-simulation does not repeat: the
  // certificate is well-formed (verify_audit), its counts unchecked, never taken as verified.
  if (rule == "oracle-safe" || rule == "sampled-mnbe-safe" || step == "rescaled-linear")
    unchecked("--rerun re-simulates the rules q-learning, ttql and ttql-safe with the step sizes analysis, "
              "algorithm1 and constant; this audit's " + rule + " / " + step + " counts stay unchecked");
  const mpq_class delta = rational(at(params, "", "delta"), "");
  // Per bound (printed, corrected): the factor in front of the square root and the logarithm.
  const Bounds scale[2] = {{1, 1}, {to_double(range, MPFR_RNDD), to_double(range, MPFR_RNDU)}};
  const Bounds log_term[2] = {log_bounds(1 / delta), log_bounds(2 * mpq_class(static_cast<unsigned long>(pairs)) / delta)};
  const auto reference =
      rule == "q-learning" ? mpfr_alpha_s(target.gamma, grid) : std::vector<std::pair<Bounds, Bounds>>{};

  std::vector<Counts> counts(grid.size());
  for (std::uint64_t run = 0; run < runs; ++run) {
    std::uint64_t x = seed + run;
    Xoshiro256 rng(splitmix64(x));
    std::vector<double> q = q0;
    Bounds e1{0, 0}, alpha{1, 1}, s{1, 1};
    enum { within, hypothesis_undecided, hypothesis_fails } hypothesis = within;
    std::size_t g = 0;
    for (std::uint64_t n = 0;; ++n) {
      const double mnbe_n = rule == "ttql-safe" ? model.mnbe(q) : 0;
      const bool transferred = rule == "ttql" || (rule == "ttql-safe" && mnbe_source <= mnbe_n);
      std::fesetround(FE_UPWARD);
      const Bounds e = error_bounds(model, q, lo, hi);
      if (n == 1) e1 = e;
      if (n >= 1) {
        if (n == grid[g]) {
          Bounds a = alpha, sv = s;
          if (!reference.empty()) {
            const auto& [ra, rs] = reference[g];
            if (a.lo > ra.hi || ra.lo > a.hi || sv.lo > rs.hi || rs.lo > sv.hi)
              reject("/rows",
                     "no audit has these rows: the double recurrences for alpha_n, S_n disagree with MPFR at n = " +
                         std::to_string(n));
            a = {std::max(a.lo, ra.lo), std::min(a.hi, ra.hi)}, sv = {std::max(sv.lo, rs.lo), std::min(sv.hi, rs.hi)};
          }
          Counts& c = counts[g];
          if (hypothesis == hypothesis_undecided) ++c.hypothesis_undecided;
          if (hypothesis == within) ++c.holds;
          for (int b = 0; hypothesis == within && b < 2; ++b) {
            const double rhs_hi = a.hi * e1.hi + scale[b].hi * std::sqrt(log_term[b].hi * sv.hi / 2);
            const double r = div_dn(mul_dn(log_term[b].lo, sv.lo), 2);
            const double rhs_lo = add_dn(mul_dn(a.lo, e1.lo), mul_dn(scale[b].lo, r > 0 ? next_down(std::sqrt(r)) : 0.0));
            c.violations[b] += e.lo > rhs_hi, c.undecided[b] += !(e.lo > rhs_hi) && !(e.hi <= rhs_lo);
          }
          if (++g == grid.size()) break;
        }
        // beta_n, c_n = gamma beta_n, and the step of alpha, S from n to n + 1
        Bounds beta{1, 1};
        if (transferred) beta = {-((-source_error.lo) / e.hi), e.lo > 0 ? source_error.hi / e.lo : INFINITY};
        if (beta.lo > 1 || beta.hi < 0)
          hypothesis = hypothesis_fails;
        else if ((beta.hi > 1 || beta.lo < 0) && hypothesis == within)
          hypothesis = hypothesis_undecided;
        const Bounds c{mul_dn(gamma.lo, std::max(beta.lo, 0.0)), gamma.hi * beta.hi};
        const double m = static_cast<double>(n), m1 = m + 1;
        const Bounds ratio{div_dn(add_dn(m, c.lo), m1), (m + c.hi) / m1};
        alpha = {mul_dn(alpha.lo, ratio.lo), alpha.hi * ratio.hi};
        s = {add_dn(div_dn(1, m1 * m1), mul_dn(mul_dn(ratio.lo, ratio.lo), s.lo)),
             1 / mul_dn(m1, m1) + ratio.hi * ratio.hi * s.hi};
      }
      std::fesetround(FE_TONEAREST);
      // the synchronous update from Q_n: one s' ~ P(.|s,a) for every real (s,a), in index
      // order; then each alias takes the value of the choice it copies
      const double step_size = step == "analysis"     ? 1.0 / static_cast<double>(n + 1)
                               : step == "algorithm1" ? 1.0 / static_cast<double>(n + 2)
                                                      : 1.0 / static_cast<double>(N);
      const std::vector<double> v = transferred ? v_source : model.values(q);
      for (std::size_t sa = 0; sa < q.size(); ++sa) {
        if (!model.real(sa)) {
          q[sa] = q[sa - 1];
          continue;
        }
        const double target_value = model.r[sa] + model.gamma * v[model.sample(sa, rng)];
        q[sa] = (1 - step_size) * q[sa] + step_size * target_value;
      }
    }
    std::fesetround(FE_TONEAREST);
  }
  const auto& rows = at(doc, "", "rows").items;
  const char* keys[2] = {"printed", "corrected"};
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const Counts& c = counts[g];
    const std::string rp = child("/rows", g);
    auto expect = [&](const Node& node, const std::string& ptr, const char* k, std::uint64_t value) {
      if (std::stoull(at(node, "", k).text) != value)
        reject(child(ptr, k), "the re-simulated runs give " + std::to_string(value));
    };
    expect(rows[g], rp, "hypothesis_holds", c.holds);
    expect(rows[g], rp, "hypothesis_undecided", c.hypothesis_undecided);
    for (int b = 0; b < 2; ++b) {
      const Node& t = at(rows[g], "", keys[b]);
      expect(t, child(rp, keys[b]), "violations", c.violations[b]);
      expect(t, child(rp, keys[b]), "undecided", c.undecided[b]);
    }
  }
}

}  // namespace chk
