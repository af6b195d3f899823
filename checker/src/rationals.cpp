#include "rationals.hpp"

#include <numeric>
#include <string>

#include "mdp_file.hpp"

namespace chk {
namespace {

constexpr std::uint64_t kMaxNum = static_cast<std::uint64_t>(INT64_MAX);

// The run of decimal digits at t[i] as a 64-bit value; false if more than 19 digits follow
// the leading zeros (10^19 < 2^64, so 19 never overflow) or none at all.
bool digits64(std::string_view t, std::size_t& i, std::uint64_t& value, std::size_t& count) {
  const std::size_t start = i;
  while (i < t.size() && t[i] == '0') ++i;
  std::size_t significant = 0;
  value = 0;
  for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i, ++significant) {
    if (significant == 19) return false;
    value = value * 10 + static_cast<std::uint64_t>(t[i] - '0');
  }
  count = i - start;
  return count > 0;
}

std::optional<SmallRational> signed_small(bool negative, std::uint64_t num, std::uint64_t den) {
  const std::uint64_t g = std::gcd(num, den);
  num /= g, den /= g;
  if (num > kMaxNum) return std::nullopt;
  return SmallRational{negative ? -static_cast<std::int64_t>(num) : static_cast<std::int64_t>(num), den};
}

}  // namespace

std::optional<SmallRational> small_number(std::string_view t) {
  std::size_t i = !t.empty() && (t[0] == '-' || t[0] == '+');
  const bool negative = i && t[0] == '-';
  std::uint64_t ip = 0;
  std::size_t ip_digits = 0, fp_digits = 0;
  if (!digits64(t, i, ip, ip_digits)) return std::nullopt;
  if (i < t.size() && t[i] == '/') {  // P/Q
    std::uint64_t den = 0;
    std::size_t den_digits = 0;
    if (!digits64(t, ++i, den, den_digits) || i != t.size() || den == 0) return std::nullopt;
    return signed_small(negative, ip, den);
  }
  // I[.F][(e|E)[+-]X]: the mantissa I F times 10^(X - |F|)
  std::uint64_t mantissa = ip;
  if (i < t.size() && t[i] == '.') {
    const std::size_t f_start = ++i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    fp_digits = i - f_start;
    if (fp_digits == 0) return std::nullopt;
    for (std::size_t k = f_start; k < i; ++k) {  // mantissa = mantissa * 10 + digit, if it fits
      const auto d = static_cast<std::uint64_t>(t[k] - '0');
      if (mantissa > (UINT64_MAX - d) / 10) return std::nullopt;
      mantissa = mantissa * 10 + d;
    }
  }
  long e = 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    const bool e_negative = ++i < t.size() && t[i] == '-';
    i += i < t.size() && (t[i] == '-' || t[i] == '+');
    std::uint64_t x = 0;
    std::size_t x_digits = 0;
    if (!digits64(t, i, x, x_digits) || x > 40) return std::nullopt;
    e = e_negative ? -static_cast<long>(x) : static_cast<long>(x);
  }
  if (i != t.size()) return std::nullopt;
  e -= static_cast<long>(fp_digits);
  if (e >= 0) {
    for (; e > 0; --e) {
      if (mantissa > kMaxNum / 10) return std::nullopt;
      mantissa *= 10;
    }
    return signed_small(negative, mantissa, 1);
  }
  if (e < -19) return std::nullopt;
  std::uint64_t den = 1;
  for (; e < 0; ++e) den *= 10;
  return signed_small(negative, mantissa, den);
}

void Rationals::push(const mpq_class& q) {
  if (mpz_sizeinbase(q.get_num_mpz_t(), 2) <= 63 && mpz_fits_ulong_p(q.get_den_mpz_t())) {
    entries_.push_back({q.get_num().get_si(), q.get_den().get_ui()});
    return;
  }
  entries_.push_back({static_cast<std::int64_t>(big_.size()), 0});
  big_.push_back(q);
}

bool Rationals::push_number(std::string_view text) {
  if (const auto s = small_number(text)) return entries_.push_back({s->num, s->den}), true;
  const auto q = parse_number(std::string(text));
  if (!q) return false;
  push(*q);
  return true;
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
