#include "json_doc.hpp"
#include "limits.hpp"
#include "mdp_file.hpp"

namespace chk {

std::optional<mpq_class> parse_number(const std::string& t) {
  std::size_t i = !t.empty() && (t[0] == '-' || t[0] == '+');
  auto digits = [&] {  // the run of decimal digits at i
    const std::size_t start = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return t.substr(start, i - start);
  };
  const std::string ip = digits();
  mpq_class q;
  if (ip.empty()) return std::nullopt;
  if (i < t.size() && t[i] == '/') {  // P/Q
    ++i;
    const std::string d = digits();
    if (d.empty() || i != t.size() || d.find_first_not_of('0') == std::string::npos) return std::nullopt;
    q = mpq_class(mpz_class(ip, 10), mpz_class(d, 10));
    q.canonicalize();
  } else {  // I[.F][(e|E)[+-]X] with |X| <= 10000
    std::string fp;
    long e = 0;
    if (i < t.size() && t[i] == '.' && (++i, (fp = digits()).empty())) return std::nullopt;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
      const bool negative = ++i < t.size() && t[i] == '-';
      i += i < t.size() && (t[i] == '-' || t[i] == '+');
      std::string x = digits();
      x.erase(0, std::min(x.find_first_not_of('0'), x.size() - 1));
      if (x.empty() || x.size() > 5 || std::stol(x) > 10000) return std::nullopt;
      e = negative ? -std::stol(x) : std::stol(x);
    }
    if (i != t.size()) return std::nullopt;
    e -= static_cast<long>(fp.size());
    mpz_class scale;
    mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(e < 0 ? -e : e));
    q = mpz_class(ip + fp, 10);  // base 10: the default base 0 reads "09" as octal
    q = e < 0 ? mpq_class(q / scale) : mpq_class(q * scale);
  }
  return t[0] == '-' ? mpq_class(-q) : q;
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
