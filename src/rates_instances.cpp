#include "ttql/rates_instances.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ttql/rational.hpp"

namespace ttql {
namespace {

// Beyond this n the O(n) sweep is replaced by the O(1) closed forms (constant c only).
constexpr std::uint64_t kSweepMaxN = 10000000;
// Terms summed exactly before the tail bounds take over in the closed forms.
constexpr std::uint64_t kClosedFormHead = 10000;
// Printed endpoints: rounded outward to this many bits (still enclosures; ~24 digits).
constexpr mpfr_prec_t kPrintedBits = 80;
// Rows carry their factor enclosures ("terms") up to this many rows; larger sweeps carry
// lhs and rhs only (a checker recomputes each side from the definitions anyway).
constexpr std::size_t kTermsMaxRows = 10000;

mpq_class nq(std::uint64_t n) { return mpq_class(mpz_class(std::to_string(n), 10)); }

RatInterval enclose(const Real& r) {
  mpfr_t lo, hi;
  mpfr_init2(lo, kPrintedBits);
  mpfr_init2(hi, kPrintedBits);
  mpfr_set(lo, r.lo(), MPFR_RNDD);
  mpfr_set(hi, r.hi(), MPFR_RNDU);
  const RatInterval out = Real::from_endpoints(lo, hi, kPrintedBits).to_rational();
  mpfr_clear(lo);
  mpfr_clear(hi);
  return out;
}

struct Ctx {
  unsigned p;
  Real q(const mpq_class& x) const { return Real(x, p); }
  Real n(std::uint64_t v) const { return Real(nq(v), p); }
  Real r(const RatInterval& x) const { return Real::from_endpoints(Real(x.lo, p).lo(), Real(x.hi, p).hi(), p); }
};

// C^1 = (1 + c) e^((0.5 - ln 2) c)
Real theorem3_constant(const Ctx& k, const mpq_class& c) {
  return k.q(1 + c) * exp((k.q(mpq_class(1, 2)) - log(k.q(2))) * k.q(c));
}

using Terms = std::vector<std::pair<const char*, RatInterval>>;
RateRow row(std::uint64_t n, const RatInterval& lhs, const RatInterval& rhs, Terms terms) {
  return RateRow{n, lhs, rhs, decide_less_equal(lhs, rhs), std::move(terms)};
}

// Row 2j is pair j's hypothesis, row 2j+1 its conclusion.
Json lemma_key(const RateSeries& s, std::uint64_t row_id) {
  const auto& [a, b] = s.lemma_pairs.at(row_id / 2);
  return Json{{"a", a}, {"b", b}, {"part", row_id % 2 ? "conclusion" : "hypothesis"}};
}

}  // namespace

std::vector<std::uint64_t> parse_n_range(const std::string& text) {
  std::vector<std::uint64_t> out;
  auto number = [](const std::string& s) {
    if (s.empty() || s.size() > 12 || !std::all_of(s.begin(), s.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
      throw std::invalid_argument("'" + s + "' is not an integer n >= 1 (at most 10^12)");
    const std::uint64_t v = std::stoull(s);
    if (v < 1) throw std::invalid_argument("n must be >= 1");
    return v;
  };
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    start = comma + 1;
    if (part.rfind("logspace:", 0) == 0) {
      const std::string spec = part.substr(9);
      const auto dots = spec.find(".."), colon = spec.rfind(':');
      if (dots == std::string::npos || colon == std::string::npos || colon < dots)
        throw std::invalid_argument("logspace needs the form logspace:a..b:k");
      const std::uint64_t a = number(spec.substr(0, dots)), b = number(spec.substr(dots + 2, colon - dots - 2)),
                          k = number(spec.substr(colon + 1));
      if (b < a || k < 2 || k > 100000) throw std::invalid_argument("logspace needs a <= b and 2 <= k <= 100000");
      for (std::uint64_t i = 0; i < k; ++i)
        out.push_back(static_cast<std::uint64_t>(std::llround(std::exp(std::log(double(a)) + (std::log(double(b)) - std::log(double(a))) * double(i) / double(k - 1)))));
    } else if (auto dots = part.find(".."); dots != std::string::npos) {
      const std::uint64_t a = number(part.substr(0, dots)), b = number(part.substr(dots + 2));
      if (b < a || b - a > 10000000) throw std::invalid_argument("a..b needs a <= b and at most 10^7 values");
      for (std::uint64_t v = a; v <= b; ++v) out.push_back(v);
    } else {
      out.push_back(number(part));
    }
    if (comma == text.size()) break;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<mpq_class> parse_nonnegative_rationals(const std::string& text, const std::string& option) {
  std::vector<mpq_class> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    std::string why;
    auto q = parse_rational(item, why);
    if (!q || *q < 0)
      throw std::invalid_argument(option + ": '" + item + "' is not a rational >= 0" + (why.empty() ? "" : ": " + why));
    out.push_back(*q);
    start = comma + 1;
  }
  return out;
}

std::vector<RateSeries> decide_rates(const DiscountedRatios& ratios, const std::vector<std::uint64_t>& ns_all,
                                     const RatesOptions& o) {
  const Ctx k{o.precision};
  const bool constant = ratios.is_constant();
  const mpq_class c = ratios.constant;
  const std::string ratio = constant ? to_rational_string(c) : "sequence";
  auto series = [&](const char* theorem, const char* form, std::string statement) {
    RateSeries s;
    s.theorem = theorem;
    s.form = form;
    s.ratio = ratio;
    s.statement = std::move(statement);
    s.definitions =
        "c_i = gamma*beta_i; alpha_n = prod_{i=1}^{n-1}(i+c_i)/prod_{i=2}^{n} i; "
        "w_k = prod_{i=n-k}^{n-1}(i+c_i)/prod_{i=n-k}^{n} i; S_n = sum_{k=0}^{n-1} w_k^2";
    return s;
  };
  RateSeries t3m = series("thm3", "middle", "alpha_n <= (n-1)^c / n * (1+c) e^((0.5-ln 2) c)");
  RateSeries t3f = series("thm3", "final", "alpha_n <= C1 / n^(1-c), C1 = (1+c) e^((0.5-ln 2) c)");
  RateSeries t2p = series("thm2", "printed",
                          c == mpq_class(1, 2) ? "S_n <= (n-2)^(2c) / n^2 * e^(2c) (1 + ln n)   [c = 0.5]"
                                               : "S_n <= e^(2c) / n^(2-2c) * (n^(1-2c)/(1-2c) - 1/(1-2c) + 1)   [c != 0.5]");
  RateSeries t2i = series("thm2", "intermediate", "S_n <= (n-2)^(2c) / n^2 * e^(2c) * sum_{t=1}^{n} t^(-2c)");
  RateSeries t1 = series("thm1", "rhs", "enclosure of alpha_n E_1 + sqrt(ln(1/delta) S_n / 2), E_1 = " +
                                            to_rational_string(o.e1) + ", delta = " + to_rational_string(o.delta));
  t1.extra_params = Json{{"e1", to_rational_string(o.e1)}, {"delta", to_rational_string(o.delta)}};
  if (!constant) {  // the sequence itself, so that a checker can recompute every row
    Json cs = Json::array();
    for (const auto& x : ratios.sequence) cs.push_back(to_rational_string(x));
    t1.extra_params["c_sequence"] = cs;
  }
  RateSeries cor = series("corollary", "constant",
                          c < mpq_class(1, 2)   ? "n S_n <= e^(2c)/(1-2c)   [from Theorem 2, c < 0.5]"
                          : c == mpq_class(1, 2) ? "n S_n / (1 + ln n) <= e   [from Theorem 2, c = 0.5]"
                                                 : "n^(2-2c) S_n <= e^(2c) 2c/(2c-1)   [from Theorem 2, 0.5 < c]");

  // Dense low n: one O(max n) sweep. Sparse high n (constant 0 <= c <= 1): O(1)-ish closed
  // forms per point (lnGamma; exact head of 10^4 terms plus a tail bound). Otherwise sweep.
  const std::uint64_t sweep_limit = std::max<std::uint64_t>(1000, 10 * ns_all.size());
  const bool closed_forms = constant && c <= 1;
  std::vector<std::uint64_t> swept, big;
  for (std::uint64_t n : ns_all) {
    if (n > ratios.max_n()) throw std::invalid_argument("n = " + std::to_string(n) + " needs more beta values than given");
    if (n > kSweepMaxN && !closed_forms)
      throw std::invalid_argument("n above 10^7 needs a constant 0 <= gamma*beta <= 1 (the O(1) tail bound)");
    (n <= sweep_limit || !closed_forms ? swept : big).push_back(n);
  }
  const Real C1 = theorem3_constant(k, c);
  const Real cc = k.q(c);
  const Real log_inv_delta = log(k.q(1 / o.delta));

  auto decide_n = [&](std::uint64_t n, const Real& alpha, const Real& s, const std::optional<Real>& psum) {
    RatInterval alpha_r = enclose(alpha), s_r = enclose(s);
    if (c == 0 && constant) alpha_r = s_r = RatInterval::point(1 / nq(n));  // exactly 1/n
    else if (n <= o.exact_lhs_max_n) {
      alpha_r = RatInterval::point(alpha_exact(n, ratios));
      s_r = RatInterval::point(s_exact(n, ratios));
    }
    const Real nn = k.n(n);
    if (constant) {
      // Theorem 3, middle: (n-1)^c / n * C1 (0^0 = 1).
      const Real power = pow(k.n(n - 1), cc);  // n = 1: 0^c
      RatInterval mid = c == 0 ? RatInterval::point(1 / nq(n)) : enclose(power / nn * C1);
      t3m.rows.push_back(row(n, alpha_r, mid, Terms{{"alpha", alpha_r}, {"power", enclose(power)}, {"C1", enclose(C1)}}));
      RatInterval fin = c == 0 ? RatInterval::point(1 / nq(n)) : enclose(C1 / pow(nn, k.q(1 - c)));
      t3f.rows.push_back(row(n, alpha_r, fin, Terms{{"alpha", alpha_r}, {"C1", enclose(C1)}}));
      // Theorem 2 as printed.
      const Real e2c = exp(k.q(2 * c));
      if (c == mpq_class(1, 2)) {
        if (n >= 2) {
          const Real b = k.n(n - 2) / (nn * nn) * e2c * (k.q(1) + log(nn));
          t2p.rows.push_back(row(n, s_r, enclose(b), Terms{{"S", s_r}}));
        } else {
          t2p.outside_domain.push_back(n);
        }
      } else {
        RatInterval b;
        if (c == 0) b = RatInterval::point(1 / nq(n));
        else {
          const Real t = k.q(1 - 2 * c);
          b = enclose(e2c / pow(nn, k.q(2 - 2 * c)) * ((pow(nn, t) - k.q(1)) / t + k.q(1)));
        }
        t2p.rows.push_back(row(n, s_r, b, Terms{{"S", s_r}}));
      }
      // Theorem 2's intermediate bound (proof, eq. sumw2): needs n >= 2 for (n-2)^(2c).
      if (n >= 2) {
        RatInterval b;
        if (c == 0) b = RatInterval::point(1 / nq(n));
        else {
          const Real base = n == 2 ? Real(k.p) : k.n(n - 2);
          b = enclose(pow(base, k.q(2 * c)) / (nn * nn) * e2c * *psum);
        }
        t2i.rows.push_back(row(n, s_r, b, Terms{{"S", s_r}, {"power_sum", enclose(*psum)}}));
      } else {
        t2i.outside_domain.push_back(n);
      }
      // Corollary's constants.
      RatInterval scaled, K;
      if (c < mpq_class(1, 2)) {
        scaled = RatInterval{s_r.lo * nq(n), s_r.hi * nq(n)};
        K = c == 0 ? RatInterval::point(1) : enclose(e2c / k.q(1 - 2 * c));
      } else if (c == mpq_class(1, 2)) {
        scaled = enclose(nn * k.r(s_r) / (k.q(1) + log(nn)));
        K = enclose(exp(k.q(1)));
      } else {
        scaled = enclose(pow(nn, k.q(2 - 2 * c)) * k.r(s_r));
        K = enclose(e2c * k.q(2 * c / (2 * c - 1)));
      }
      cor.rows.push_back(row(n, scaled, K, Terms{{"S", s_r}}));
    }
    // Theorem 1's right-hand side (an enclosure; the audit against runs compares E_n with it).
    const RatInterval rhs = enclose(k.r(alpha_r) * k.q(o.e1) + sqrt(log_inv_delta * k.r(s_r) / k.q(2)));
    RateRow r1{n, rhs, rhs, Verdict::holds, Terms{{"alpha", alpha_r}, {"S", s_r}}};
    t1.rows.push_back(r1);
  };

  const bool need_psum = constant;
  sweep_rates(ratios, swept, o.precision, need_psum, [&](std::uint64_t n, const RateValues& v) {
    decide_n(n, v.alpha, v.s, v.power_sum);
  });
  for (std::uint64_t n : big)
    decide_n(n, alpha_closed_form(n, c, o.precision), s_with_tail_bound(n, c, o.precision, kClosedFormHead),
             power_sum(n, 2 * c, o.precision, kClosedFormHead));
  std::vector<RateSeries> out;
  if (constant) out = {t3m, t3f, t2p, t2i, cor, t1};
  else out = {t1};
  return out;
}

RateSeries decide_lemma2(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& ab, unsigned precision) {
  RateSeries s;
  s.theorem = "lemma2";
  s.form = "hypothesis+conclusion";
  s.ratio = "-";
  s.statement = "if a < b then sum_{i=a}^{b} 1/i <= 1/a + ln(b) - ln(a)";
  s.definitions = "rows come in pairs: n = 2j for the hypothesis a < b (as a <= b - 1), n = 2j+1 for the conclusion";
  std::uint64_t j = 0;
  for (const auto& [a, b] : ab) {
    if (a < 1 || b < a) throw std::invalid_argument("lemma2 needs 1 <= a <= b");
    s.rows.push_back(row(2 * j, RatInterval::point(nq(a)), RatInterval::point(nq(b) - 1), {}));
    s.lemma_pairs.emplace_back(a, b);
    const Real lhs = harmonic_range(a, b, precision);
    const Real rhs = Real(1 / nq(a), precision) + log(Real(nq(b), precision)) - log(Real(nq(a), precision));
    RatInterval l = enclose(lhs), r = a == b ? RatInterval::point(1 / nq(a)) : enclose(rhs);
    if (b - a <= 200) {  // exact sum: small ranges are decided exactly
      mpq_class exact = 0;
      for (std::uint64_t i = a; i <= b; ++i) exact += 1 / nq(i);
      l = RatInterval::point(exact);
    }
    s.rows.push_back(row(2 * j + 1, l, r, {}));
    ++j;
  }
  return s;
}

std::vector<VerdictRun> merge_runs(const RateSeries& s) {
  std::vector<VerdictRun> runs;
  for (const auto& r : s.rows) {
    if (!runs.empty() && runs.back().verdict == r.verdict && s.theorem != "lemma2") runs.back().last = r.n;
    else runs.push_back(VerdictRun{r.n, r.n, r.verdict});
  }
  return runs;
}

std::string rate_file_name(const RateSeries& s) {
  auto token = [](std::string t) {
    for (char& ch : t)
      if (ch == '/') ch = '_';
    return t;
  };
  return s.theorem + "-" + token(s.form) + (s.ratio == "-" ? "" : "-c" + token(s.ratio)) + ".json";
}

Json rate_certificate_json(const RateSeries& s, unsigned precision, const std::string& file, bool with_terms) {
  Json rows = Json::array();
  for (const auto& r : s.rows) {
    Json j = s.theorem == "lemma2" ? lemma_key(s, r.n) : Json{{"n", r.n}};
    j["lhs"] = interval_json(r.lhs);
    j["rhs"] = interval_json(r.rhs);
    j["verdict"] = verdict_name(r.verdict);
    if (s.theorem != "lemma2" && s.rows.size() <= kTermsMaxRows && with_terms) {
      Json terms = Json::object();
      for (const auto& [name, value] : r.terms) terms[name] = interval_json(value);
      j["terms"] = terms;
    }
    rows.push_back(j);
  }
  Json params{{"gamma_beta", s.ratio}, {"form", s.form}};
  for (const auto& [key, value] : s.extra_params.items()) params[key] = value;
  return Json{{"format", kCertFormat},
              {"tool", std::string("ttql-certify ") + TTQL_VERSION},
              {"theorem", s.theorem},
              {"params", params},
              {"statement", s.statement},
              {"definitions", s.definitions},
              {"precision_bits", precision},
              {"outside_domain", s.outside_domain},
              {"rows", rows},
              {"file", file}};
}

Json rate_summary_rows(const RateSeries& s, const std::string& file) {
  Json out = Json::array();
  std::size_t i = 0;
  // A summary row "a..b" claims every n from a to b, so a run of the grid is split where the
  // grid skips an n (a checker requires a certificate row for every n a summary row claims).
  std::vector<VerdictRun> runs;
  for (const auto& r : s.rows) {
    if (!runs.empty() && runs.back().verdict == r.verdict && runs.back().last + 1 == r.n && s.theorem != "lemma2")
      runs.back().last = r.n;
    else
      runs.push_back(VerdictRun{r.n, r.n, r.verdict});
  }
  for (const auto& run : runs) {
    RatInterval lhs = s.rows[i].lhs, rhs = s.rows[i].rhs;
    for (; i < s.rows.size() && s.rows[i].n <= run.last; ++i) {
      lhs = RatInterval{std::min(lhs.lo, s.rows[i].lhs.lo), std::max(lhs.hi, s.rows[i].lhs.hi)};
      rhs = RatInterval{std::min(rhs.lo, s.rows[i].rhs.lo), std::max(rhs.hi, s.rows[i].rhs.hi)};
    }
    Json n = run.first == run.last ? Json(run.first) : Json(std::to_string(run.first) + ".." + std::to_string(run.last));
    Json params{{"gamma_beta", s.ratio}, {"n", n}, {"form", s.form}};
    if (s.theorem == "lemma2") params = lemma_key(s, s.rows[i - 1].n);
    out.push_back(Json{{"theorem", s.theorem}, {"params", params}, {"verdict", verdict_name(run.verdict)},
                       {"lhs", interval_json(lhs)}, {"rhs", interval_json(rhs)}, {"file", file}});
  }
  return out;
}

}  // namespace ttql
