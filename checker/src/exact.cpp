#include "exact.hpp"

#include "json_doc.hpp"
#include "limits.hpp"

namespace chk {

static bool digits_only(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

std::optional<mpq_class> parse_number(const std::string& t) {
  std::string s = t;
  bool neg = !s.empty() && s[0] == '-';
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) s = s.substr(1);
  if (auto slash = s.find('/'); slash != std::string::npos) {
    std::string n = s.substr(0, slash), d = s.substr(slash + 1);
    if (!digits_only(n) || !digits_only(d)) return std::nullopt;
    mpz_class den(d, 10);
    if (den == 0) return std::nullopt;
    mpq_class q(mpz_class(n, 10), den);
    q.canonicalize();
    return neg ? mpq_class(-q) : q;
  }
  long e = 0;
  if (auto p = s.find_first_of("eE"); p != std::string::npos) {
    std::string ex = s.substr(p + 1);
    s = s.substr(0, p);
    bool eneg = !ex.empty() && ex[0] == '-';
    if (!ex.empty() && (ex[0] == '-' || ex[0] == '+')) ex = ex.substr(1);
    if (!digits_only(ex)) return std::nullopt;
    ex.erase(0, std::min(ex.find_first_not_of('0'), ex.size() - 1));
    if (ex.size() > 5 || std::stol(ex) > 10000) return std::nullopt;
    e = eneg ? -std::stol(ex) : std::stol(ex);
  }
  std::string ip = s, fp;
  if (auto dot = s.find('.'); dot != std::string::npos) {
    ip = s.substr(0, dot);
    fp = s.substr(dot + 1);
    if (!digits_only(fp)) return std::nullopt;
  }
  if (!digits_only(ip)) return std::nullopt;
  e -= static_cast<long>(fp.size());
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(e < 0 ? -e : e));
  mpq_class q(mpz_class(ip + fp, 10));  // base 10: the default base 0 reads "09" as octal
  q = e < 0 ? mpq_class(q / scale) : mpq_class(q * scale);
  return neg ? mpq_class(-q) : q;
}

void bellman_residuals(const Mdp& m, const std::vector<mpq_class>& q, const std::string& ptr,
                       const std::function<void(std::size_t, const mpz_class&, const mpz_class&)>& visit) {
  mpz_class D = 1;  // q(i) = Q[i] / D
  for (const auto& x : q) {
    if (mpz_divisible_p(D.get_mpz_t(), x.get_den_mpz_t())) continue;
    mpz_lcm(D.get_mpz_t(), D.get_mpz_t(), x.get_den_mpz_t());
    const std::size_t bits = mpz_sizeinbase(D.get_mpz_t(), 2);
    if (bits > kMaxCommonDenominatorBits || bits * q.size() > (std::size_t{1} << 30))
      beyond_limit(ptr, "the common denominator of q has at most " + std::to_string(kMaxCommonDenominatorBits) +
                            " bits, and times S*A at most 2^30");
  }
  std::vector<mpz_class> Q(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    mpz_divexact(Q[i].get_mpz_t(), D.get_mpz_t(), q[i].get_den_mpz_t());
    Q[i] *= q[i].get_num();
  }
  std::vector<const mpz_class*> V(m.S);  // max_a Q(s, a)
  for (std::size_t s = 0; s < m.S; ++s) {
    V[s] = &Q[s * m.A];
    for (std::size_t a = 1; a < m.A; ++a) V[s] = Q[s * m.A + a] > *V[s] ? &Q[s * m.A + a] : V[s];
  }
  const mpz_class &gn = m.gamma.get_num(), &gd = m.gamma.get_den();
  mpz_class B, E, t, num, den;
  for (std::size_t i = 0; i < q.size(); ++i) {
    B = 1;  // the row's common denominator: P(s,a,j) = B * p_j / B
    for (const auto& [j, p] : m.P[i]) mpz_lcm(B.get_mpz_t(), B.get_mpz_t(), p.get_den_mpz_t());
    E = 0;
    for (const auto& [j, p] : m.P[i]) {
      mpz_divexact(t.get_mpz_t(), B.get_mpz_t(), p.get_den_mpz_t());
      E += t * p.get_num() * *V[j];
    }
    // T q - q = r + gamma E / (B D) - Q / D, with r = rn/rd and gamma = gn/gd, over rd gd B D
    const mpz_class &rn = m.r[i].get_num(), &rd = m.r[i].get_den();
    num = rn * gd * B * D + rd * gn * E - rd * gd * B * Q[i];
    den = rd * gd * B * D;
    visit(i, num, den);
  }
}

mpq_class abs_of(const mpq_class& x) { return x < 0 ? mpq_class(-x) : x; }

}  // namespace chk
