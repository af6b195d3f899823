#include "rationals.hpp"

#include <numeric>
#include <string>

#include "mdp_file.hpp"

namespace chk {

// The checker's one reader of an input number's text (docs/input-format.md, "Numbers"):
// [+-]I[.F][(e|E)[+-]X] with |X| <= 10000, or [+-]P/Q with Q > 0. Read once, then valued in
// 64 bits when both parts fit (almost every probability and reward: no GMP allocation), else in GMP.
bool Rationals::push_number(std::string_view t) {
  std::size_t i = !t.empty() && (t[0] == '-' || t[0] == '+');
  const bool negative = i && t[0] == '-';
  auto digits = [&] {  // the run of decimal digits at i
    const std::size_t start = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return t.substr(start, i - start);
  };
  const std::string_view ip = digits();
  std::string_view fp, den;
  long e = 0;  // the value is (ip fp) / den * 10^e
  if (ip.empty()) return false;
  if (i < t.size() && t[i] == '/') {  // P/Q
    ++i, den = digits();
    if (den.find_first_not_of('0') == std::string_view::npos) return false;  // empty or zero
  } else {
    if (i < t.size() && t[i] == '.' && (++i, (fp = digits()).empty())) return false;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
      const bool minus = ++i < t.size() && t[i] == '-';
      i += i < t.size() && (t[i] == '-' || t[i] == '+');
      std::string_view x = digits();
      if (x.empty()) return false;
      x.remove_prefix(std::min(x.find_first_not_of('0'), x.size() - 1));
      if (x.size() > 5 || std::stol(std::string(x)) > 10000) return false;
      e = minus ? -std::stol(std::string(x)) : std::stol(std::string(x));
    }
    e -= static_cast<long>(fp.size());
  }
  if (i != t.size()) return false;
  auto fits = [](std::string_view a, std::string_view b, std::uint64_t& v) {  // a b as one integer, below 10^19
    std::size_t significant = 0;
    v = 0;
    for (std::string_view s : {a, b})
      for (char c : s)
        if ((v || c != '0') && ++significant > 19) return false;
        else v = v * 10 + static_cast<std::uint64_t>(c - '0');
    return true;
  };
  std::uint64_t num = 0, q = 1;
  constexpr std::uint64_t kMaxNum = static_cast<std::uint64_t>(INT64_MAX);
  if (fits(ip, fp, num) && (den.empty() || fits(den, {}, q)) && e >= -19 && e <= 18) {
    long k = e;
    for (; k > 0 && num <= kMaxNum / 10; --k) num *= 10;
    for (; k < 0; ++k) q *= 10;  // at most 10^19 < 2^64
    const std::uint64_t g = std::gcd(num, q);
    if (k == 0 && num / g <= kMaxNum)
      return entries_.push_back({static_cast<std::int64_t>(negative ? 0 - num / g : num / g), q / g}), true;
  }
  mpz_class n(std::string(ip) + std::string(fp), 10), d(den.empty() ? "1" : std::string(den), 10), scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(e < 0 ? -e : e));
  (e < 0 ? d : n) *= scale;
  mpq_class value(negative ? mpz_class(-n) : n, d);
  value.canonicalize();
  return push(value), true;
}

std::optional<mpq_class> parse_number(const std::string& text) {
  Rationals one;
  return one.push_number(text) ? std::optional<mpq_class>(one[0]) : std::nullopt;
}

void Rationals::push(const mpq_class& q) {
  if (mpz_sizeinbase(q.get_num_mpz_t(), 2) <= 63 && mpz_fits_ulong_p(q.get_den_mpz_t())) {
    entries_.push_back({q.get_num().get_si(), q.get_den().get_ui()});
    return;
  }
  entries_.push_back({static_cast<std::int64_t>(big_.size()), 0});
  big_.push_back(q);
}

void Rationals::view(std::size_t i, RationalView& out) const {
  const Entry& e = entries_[i];
  if (e.den == 0) {
    const mpq_class& q = big_[static_cast<std::size_t>(e.num)];
    out.num = q.get_num_mpz_t(), out.den = q.get_den_mpz_t();
    return;
  }
  out.limbs[0] = e.num < 0 ? 0 - static_cast<std::uint64_t>(e.num) : static_cast<std::uint64_t>(e.num);
  out.limbs[1] = e.den;
  out.num = mpz_roinit_n(&out.num_storage, &out.limbs[0], e.num < 0 ? -1 : e.num > 0 ? 1 : 0);
  out.den = mpz_roinit_n(&out.den_storage, &out.limbs[1], 1);
}

void Rationals::get(std::size_t i, mpq_class& out) const {
  const Entry& e = entries_[i];
  if (e.den == 0)
    out = big_[static_cast<std::size_t>(e.num)];
  else
    mpq_set_si(out.get_mpq_t(), e.num, e.den);
}

mpq_class Rationals::operator[](std::size_t i) const {
  mpq_class q;
  get(i, q);
  return q;
}

std::optional<SmallRational> Rationals::small(std::size_t i) const {
  if (const Entry& e = entries_[i]; e.den) return SmallRational{e.num, e.den};
  return std::nullopt;
}

int Rationals::sign(std::size_t i) const {
  const Entry& e = entries_[i];
  if (e.den == 0) return sgn(big_[static_cast<std::size_t>(e.num)]);
  return (e.num > 0) - (e.num < 0);
}

bool Rationals::equal(std::size_t i, const Rationals& other, std::size_t j) const {
  const Entry &a = entries_[i], &b = other.entries_[j];
  if (a.den && b.den) return a.num == b.num && a.den == b.den;  // both canonical
  if (a.den || b.den) return false;  // a value held inline is never in the fallback
  return big_[static_cast<std::size_t>(a.num)] == other.big_[static_cast<std::size_t>(b.num)];
}

bool Rationals::operator==(const Rationals& other) const {
  if (size() != other.size()) return false;
  for (std::size_t i = 0; i < size(); ++i)
    if (!equal(i, other, i)) return false;
  return true;
}

std::size_t Rationals::digits(std::size_t i) const {
  RationalView v;
  view(i, v);
  return mpz_sizeinbase(v.num, 10) + mpz_sizeinbase(v.den, 10);
}

void Rationals::push_small(SmallRational q) { entries_.push_back({q.num, q.den}); }

void Rationals::push_copy(const Rationals& from, std::size_t i) {
  const Entry& e = from.entries_[i];
  if (e.den) return entries_.push_back(e);
  entries_.push_back({static_cast<std::int64_t>(big_.size()), 0});
  big_.push_back(from.big_[static_cast<std::size_t>(e.num)]);
}

void Rationals::truncate(std::size_t n) {
  for (; entries_.size() > n; entries_.pop_back())
    if (entries_.back().den == 0) big_.pop_back();  // fallback entries are pushed in order
}

std::pair<mpq_class, mpq_class> min_max(const Rationals& x) {
  std::pair<mpq_class, mpq_class> out{x[0], x[0]};
  mpq_class v;
  for (std::size_t i = 1; i < x.size(); ++i) {
    x.get(i, v);
    if (v < out.first) out.first = v;
    if (v > out.second) out.second = v;
  }
  return out;
}

mpq_class max_abs(const Rationals& x) {
  mpq_class m = 0, v;
  for (std::size_t i = 0; i < x.size(); ++i) {
    x.get(i, v);
    if (abs(v) > m) m = abs(v);
  }
  return m;
}

}  // namespace chk
