#include "ttql/core/rational.hpp"
#include "ttql/core/errors.hpp"

#include <cctype>
#include <stdexcept>

namespace ttql {
namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

mpz_class pow10(unsigned long k) {
  mpz_class r;
  mpz_ui_pow_ui(r.get_mpz_t(), 10, k);
  return r;
}

std::optional<mpz_class> parse_integer(std::string_view s, std::string& why) {
  bool negative = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  if (!all_digits(s)) {
    why = "not an integer";
    return std::nullopt;
  }
  mpz_class z(std::string(s), 10);
  return negative ? mpz_class(-z) : z;
}

std::optional<mpq_class> parse_decimal(std::string_view s, std::string& why) {
  bool negative = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  long exponent = 0;
  if (auto e = s.find_first_of("eE"); e != std::string_view::npos) {
    std::string_view exp_text = s.substr(e + 1);
    s = s.substr(0, e);
    bool exp_negative = false;
    if (!exp_text.empty() && (exp_text[0] == '-' || exp_text[0] == '+')) {
      exp_negative = exp_text[0] == '-';
      exp_text.remove_prefix(1);
    }
    if (!all_digits(exp_text)) {
      why = "malformed exponent";
      return std::nullopt;
    }
    // Leading zeros are harmless; count significant exponent digits only.
    while (exp_text.size() > 1 && exp_text[0] == '0') exp_text.remove_prefix(1);
    if (exp_text.size() > 6 || std::stol(std::string(exp_text)) > kMaxDecimalExponent) {
      why = "exponent beyond +-" + std::to_string(kMaxDecimalExponent);
      return std::nullopt;
    }
    exponent = std::stol(std::string(exp_text));
    if (exp_negative) exponent = -exponent;
  }
  std::string_view int_part = s, frac_part;
  if (auto dot = s.find('.'); dot != std::string_view::npos) {
    int_part = s.substr(0, dot);
    frac_part = s.substr(dot + 1);
    if (!all_digits(frac_part)) {
      why = "malformed fraction digits";
      return std::nullopt;
    }
  }
  if (!all_digits(int_part)) {
    why = "not a number";
    return std::nullopt;
  }
  mpz_class digits(std::string(int_part) + std::string(frac_part), 10);
  exponent -= static_cast<long>(frac_part.size());
  mpq_class value;
  if (exponent >= 0) {
    value = mpq_class(digits * pow10(static_cast<unsigned long>(exponent)));
  } else {
    value = mpq_class(digits, pow10(static_cast<unsigned long>(-exponent)));
    value.canonicalize();
  }
  return negative ? mpq_class(-value) : value;
}

}  // namespace

std::optional<mpq_class> parse_rational(std::string_view text, std::string& why) {
  if (text.empty()) {
    why = "empty number";
    return std::nullopt;
  }
  if (auto slash = text.find('/'); slash != std::string_view::npos) {
    auto num = parse_integer(text.substr(0, slash), why);
    if (!num) {
      why = "numerator: " + why;
      return std::nullopt;
    }
    std::string_view den_text = text.substr(slash + 1);
    if (!den_text.empty() && (den_text[0] == '-' || den_text[0] == '+')) {
      why = "denominator must be an unsigned integer";
      return std::nullopt;
    }
    auto den = parse_integer(den_text, why);
    if (!den) {
      why = "denominator: " + why;
      return std::nullopt;
    }
    if (*den == 0) {
      why = "zero denominator";
      return std::nullopt;
    }
    mpq_class q(*num, *den);
    q.canonicalize();
    return q;
  }
  return parse_decimal(text, why);
}

bool parse_short_decimal(std::string_view s, ShortDecimal& out) {
  std::size_t i = 0;
  out.negative = false;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) out.negative = s[i++] == '-';
  std::uint64_t mantissa = 0;
  int significant = 0, fraction_digits = 0, digits = 0;
  auto take_digits = [&](bool fraction) {
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i, ++digits) {
      if (mantissa == 0 && s[i] == '0') {  // a leading zero is not significant
        fraction_digits += fraction;
        continue;
      }
      if (++significant > 19) return false;
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(s[i] - '0');
      fraction_digits += fraction;
    }
    return true;
  };
  if (!take_digits(false) || digits == 0) return false;
  if (i < s.size() && s[i] == '.') {
    ++i;
    const int before = digits;
    if (!take_digits(true) || digits == before) return false;
  }
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) exp_negative = s[i++] == '-';
    const std::size_t start = i;
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i)
      if ((exponent = exponent * 10 + (s[i] - '0')) > 100000) return false;
    if (i == start || exponent > kMaxDecimalExponent) return false;  // parse_rational rejects it
    if (exp_negative) exponent = -exponent;
  }
  if (i != s.size()) return false;
  exponent -= fraction_digits;
  if (mantissa == 0) exponent = 0;
  if (exponent < -19 || exponent > 19) return false;
  out.mantissa = mantissa;
  out.exponent = static_cast<int>(exponent);
  return true;
}

void assign_short_decimal(mpq_class& q, const ShortDecimal& d) {
  std::uint64_t num = d.mantissa;
  if (d.exponent >= 0) {
    mpz_set_ui(q.get_num_mpz_t(), num);
    if (d.exponent > 0) {
      mpz_class scale;
      mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(d.exponent));
      mpz_mul(q.get_num_mpz_t(), q.get_num_mpz_t(), scale.get_mpz_t());
    }
    mpz_set_ui(q.get_den_mpz_t(), 1);
  } else {
    // num / (2^k 5^k): cancel the common factors 2 and 5 of num.
    int twos = 0, fives = 0;
    const int k = -d.exponent;
    while (twos < k && num % 2 == 0) num /= 2, ++twos;
    while (fives < k && num % 5 == 0) num /= 5, ++fives;
    std::uint64_t den = 1;
    for (int j = twos; j < k; ++j) den *= 2;
    for (int j = fives; j < k; ++j) den *= 5;
    mpz_set_ui(q.get_num_mpz_t(), num);
    mpz_set_ui(q.get_den_mpz_t(), den);
  }
  if (d.negative) mpz_neg(q.get_num_mpz_t(), q.get_num_mpz_t());
}

std::string to_rational_string(const mpq_class& x) {
  if (x.get_den() == 1) return x.get_num().get_str();
  return x.get_num().get_str() + "/" + x.get_den().get_str();
}

mpq_class abs_q(const mpq_class& x) { return x < 0 ? mpq_class(-x) : x; }

mpq_class round_to_decimal(const mpq_class& x, int significant_digits, Rounding direction) {
  if (x == 0) return x;
  // k with 10^(k-1) <= |x| < 10^k: start from the digit counts, then correct exactly.
  const mpq_class a = abs_q(x);
  long k = static_cast<long>(mpz_sizeinbase(a.get_num().get_mpz_t(), 10)) -
           static_cast<long>(mpz_sizeinbase(a.get_den().get_mpz_t(), 10));
  auto power = [](long e) {
    return e >= 0 ? mpq_class(pow10(static_cast<unsigned long>(e))) : mpq_class(1, pow10(static_cast<unsigned long>(-e)));
  };
  while (a >= power(k)) ++k;
  while (a < power(k - 1)) --k;
  long shift = significant_digits - k;  // scale x by 10^shift to get ~sig digits
  mpq_class scaled = x;
  if (shift >= 0)
    scaled *= mpq_class(pow10(static_cast<unsigned long>(shift)));
  else
    scaled /= mpq_class(pow10(static_cast<unsigned long>(-shift)));
  mpz_class n;
  switch (direction) {
    case Rounding::down: mpz_fdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t()); break;
    case Rounding::up: mpz_cdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t()); break;
    case Rounding::nearest: {
      mpq_class half_up = scaled + mpq_class(1, 2);
      mpz_fdiv_q(n.get_mpz_t(), half_up.get_num_mpz_t(), half_up.get_den_mpz_t());
      break;
    }
  }
  mpq_class r(n);
  if (shift >= 0)
    r /= mpq_class(pow10(static_cast<unsigned long>(shift)));
  else
    r *= mpq_class(pow10(static_cast<unsigned long>(-shift)));
  return r;
}

std::string to_decimal_string(const mpq_class& x) {
  mpz_class den = x.get_den();
  unsigned long twos = mpz_remove(den.get_mpz_t(), den.get_mpz_t(), mpz_class(2).get_mpz_t());
  unsigned long fives = mpz_remove(den.get_mpz_t(), den.get_mpz_t(), mpz_class(5).get_mpz_t());
  TTQL_EXPECT(den == 1, "not a decimal rational");
  unsigned long places = std::max(twos, fives);
  mpz_class scaled = x.get_num() * pow10(places) / x.get_den();  // exact
  bool negative = scaled < 0;
  std::string digits = (negative ? mpz_class(-scaled) : scaled).get_str();
  if (places > 0) {
    if (digits.size() <= places) digits.insert(0, places - digits.size() + 1, '0');
    digits.insert(digits.size() - places, ".");
  }
  return negative ? "-" + digits : digits;
}

}  // namespace ttql
