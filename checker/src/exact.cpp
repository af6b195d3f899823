#include "exact.hpp"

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

std::vector<mpq_class> bellman(const Mdp& m, const std::vector<mpq_class>& q) {
  std::vector<const mpq_class*> v(m.S);
  for (std::size_t s = 0; s < m.S; ++s) {
    v[s] = &q[s * m.A];
    for (std::size_t a = 1; a < m.A; ++a)
      if (q[s * m.A + a] > *v[s]) v[s] = &q[s * m.A + a];
  }
  std::vector<mpq_class> out(m.S * m.A);
  mpq_class e;
  for (std::size_t i = 0; i < out.size(); ++i) {
    e = 0;
    for (const auto& [s, p] : m.P[i]) e += p * *v[s];
    out[i] = m.r[i] + m.gamma * e;
  }
  return out;
}

mpq_class abs_of(const mpq_class& x) { return x < 0 ? mpq_class(-x) : x; }

}  // namespace chk
