#include "ttql/results/rates_instances.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ttql/core/rational.hpp"
#include "ttql/core/sha256.hpp"
#include "ttql/results/rates_endpoints.hpp"

namespace ttql {
namespace {

// Beyond this n the O(n) sweep is replaced by the O(1) closed forms (constant c only).
constexpr std::uint64_t kSweepMaxN = 10000000;
// Terms summed exactly before the tail bounds take over in the closed forms.
constexpr std::uint64_t kClosedFormHead = 10000;
// Rows carry their factor enclosures ("terms") up to this many rows; larger sweeps carry
// lhs and rhs only (a checker recomputes each side from the definitions anyway).
constexpr std::size_t kTermsMaxRows = 10000;

mpq_class nq(std::uint64_t n) { return mpq_class(mpz_class(std::to_string(n), 10)); }

struct Ctx {
  unsigned p;
  Real q(const mpq_class& x) const { return Real(x, p); }
  Real n(std::uint64_t v) const { return Real(nq(v), p); }
  Quantity point(const mpq_class& x) const { return Quantity::point(x, p); }
};

// C^1 = (1 + c) e^((0.5 - ln 2) c)
Real theorem3_constant(const Ctx& k, const mpq_class& c) {
  return k.q(1 + c) * exp((k.q(mpq_class(1, 2)) - log(k.q(2))) * k.q(c));
}

using Terms = std::vector<std::pair<const char*, Quantity>>;

// A row's sides and terms, scaled and rounded to the endpoint bound; the verdict follows
// from the written enclosures (a positive scale does not change it).
RateRow row(std::uint64_t n, const Quantity& lhs, const Quantity& rhs, const Terms& terms) {
  RateRow r;
  r.n = n;
  r.scale = row_scale({&lhs, &rhs});
  r.lhs = bounded_enclosure(lhs, r.scale);
  r.rhs = bounded_enclosure(rhs, r.scale);
  r.verdict = decide_less_equal(r.lhs, r.rhs);
  for (const auto& [name, q] : terms) {
    const std::uint64_t scale = row_scale({&q});
    r.terms.emplace_back(name, ScaledInterval{bounded_enclosure(q, scale), scale});
  }
  return r;
}

bool small_rational(const mpq_class& x) {
  return mpz_sizeinbase(x.get_num_mpz_t(), 2) <= kExactRatioBits && mpz_sizeinbase(x.get_den_mpz_t(), 2) <= kExactRatioBits;
}

// Row 2j is pair j's hypothesis, row 2j+1 its conclusion.
Json lemma_key(const RateSeries& s, std::uint64_t row_id) {
  const auto& [a, b] = s.lemma_pairs.at(row_id / 2);
  return Json{{"a", a}, {"b", b}, {"part", row_id % 2 ? "conclusion" : "hypothesis"}};
}

Json scaled_json(const RatInterval& e, std::uint64_t scale) {
  Json j = interval_json(e);
  if (scale != 0) j["scale"] = scale;
  return j;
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
  const mpq_class c_max(mpz_class(std::to_string(kMaxRatesC), 10));
  auto too_large = [&](const mpq_class& x) { return x > c_max; };
  if (too_large(ratios.constant) || std::any_of(ratios.sequence.begin(), ratios.sequence.end(), too_large))
    throw std::invalid_argument("gamma*beta above 10^15: beyond the range of the rates certificates (docs/rates.md)");
  const WideExponentRange wide;  // (n-1)^c and e^(2c) for large c; before every Real below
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
  t1.claims = false;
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

  // Exact alpha_n and S_n while they stay small: n <= exact_lhs_max_n and small c_i.
  bool small_ratios = std::all_of(ratios.sequence.begin(), ratios.sequence.end(), small_rational) && small_rational(c);
  auto decide_n = [&](std::uint64_t n, const Real& alpha, const Real& s, const std::optional<Real>& psum) {
    Quantity A = Quantity::of(alpha), S = Quantity::of(s);
    if (c == 0 && constant) A = S = k.point(1 / nq(n));  // exactly 1/n
    else if (n <= o.exact_lhs_max_n && small_ratios) {
      A = k.point(alpha_exact(n, ratios));
      S = k.point(s_exact(n, ratios));
    }
    const Real nn = k.n(n);
    if (constant) {
      const Quantity one_over_n = k.point(1 / nq(n));
      // Theorem 3, middle: (n-1)^c / n * C1 (0^0 = 1).
      const Real power = pow(k.n(n - 1), cc);  // n = 1: 0^c
      t3m.rows.push_back(row(n, A, c == 0 ? one_over_n : Quantity::of(power / nn * C1),
                             Terms{{"alpha", A}, {"power", Quantity::of(power)}, {"C1", Quantity::of(C1)}}));
      t3f.rows.push_back(row(n, A, c == 0 ? one_over_n : Quantity::of(C1 / pow(nn, k.q(1 - c))),
                             Terms{{"alpha", A}, {"C1", Quantity::of(C1)}}));
      // Theorem 2 as printed. At c = 1/2 its (n-2)^(2c) = n - 2 is an integer power, defined
      // at n = 1 too (-1, so the bound is -e there).
      const Real e2c = exp(k.q(2 * c));
      Quantity printed = one_over_n;
      if (c == mpq_class(1, 2)) {
        printed = Quantity::of(k.q(nq(n) - 2) / (nn * nn) * e2c * (k.q(1) + log(nn)));
      } else if (c != 0) {
        const Real t = k.q(1 - 2 * c);
        printed = Quantity::of(e2c / pow(nn, k.q(2 - 2 * c)) * ((pow(nn, t) - k.q(1)) / t + k.q(1)));
      }
      t2p.rows.push_back(row(n, S, printed, Terms{{"S", S}}));
      // Theorem 2's intermediate bound (proof, eq. sumw2). At n = 1 its (n-2)^(2c) = (-1)^(2c)
      // is defined only when 2c is an integer.
      const mpq_class two_c = 2 * c;
      const bool integer_power = two_c.get_den() == 1;
      if (n >= 2 || integer_power) {
        Quantity b = one_over_n;
        if (c != 0) {
          const Real base_power = n >= 2 ? pow(n == 2 ? Real(k.p) : k.n(n - 2), k.q(two_c))
                                         : k.q(mpz_even_p(two_c.get_num_mpz_t()) ? 1 : -1);
          b = Quantity::of(base_power / (nn * nn) * e2c * *psum);
        }
        t2i.rows.push_back(row(n, S, b, Terms{{"S", S}, {"power_sum", Quantity::of(*psum)}}));
      } else {
        t2i.outside_domain.push_back(n);
      }
      // Corollary's constants.
      Quantity scaled = Quantity::of(nn * S.real), K = k.point(1);
      if (c < mpq_class(1, 2)) {
        if (S.exact) scaled = k.point(*S.exact * nq(n));
        if (c != 0) K = Quantity::of(e2c / k.q(1 - 2 * c));
      } else if (c == mpq_class(1, 2)) {
        scaled = Quantity::of(nn * S.real / (k.q(1) + log(nn)));
        K = Quantity::of(exp(k.q(1)));
      } else {
        scaled = Quantity::of(pow(nn, k.q(2 - 2 * c)) * S.real);
        K = Quantity::of(e2c * k.q(2 * c / (2 * c - 1)));
      }
      cor.rows.push_back(row(n, scaled, K, Terms{{"S", S}}));
    }
    // Theorem 1's right-hand side (an enclosure; the audit against runs compares E_n with it).
    const Quantity rhs = Quantity::of(A.real * k.q(o.e1) + sqrt(log_inv_delta * S.real / k.q(2)));
    RateRow r1 = row(n, rhs, rhs, Terms{{"alpha", A}, {"S", S}});
    r1.verdict = Verdict::holds;
    t1.rows.push_back(r1);
  };

  // The sweep carries the power sum (an exp and a log per step) only up to sweep_limit; swept
  // points beyond it (c > 1) take it from power_sum's exact head and integral tail.
  const bool need_psum = constant;
  // sum_{t<=n} t^-2c for sparse n: beyond the head, the head summed once plus the integral tail.
  std::optional<Real> psum_head;
  auto sparse_psum = [&](std::uint64_t n) {
    if (n <= kClosedFormHead) return power_sum(n, 2 * c, o.precision, kClosedFormHead);
    if (!psum_head) psum_head = power_sum(kClosedFormHead, 2 * c, o.precision, kClosedFormHead);
    return *psum_head + power_sum_tail(kClosedFormHead, n, 2 * c, o.precision);
  };
  std::vector<std::uint64_t> dense, sparse;
  for (std::uint64_t n : swept) (n <= sweep_limit ? dense : sparse).push_back(n);
  sweep_rates(ratios, dense, o.precision, need_psum, [&](std::uint64_t n, const RateValues& v) {
    decide_n(n, v.alpha, v.s, v.power_sum);
  });
  sweep_rates(ratios, sparse, o.precision, false, [&](std::uint64_t n, const RateValues& v) {
    decide_n(n, v.alpha, v.s, need_psum ? std::optional<Real>(sparse_psum(n)) : std::nullopt);
  });
  for (std::uint64_t n : big)
    decide_n(n, alpha_closed_form(n, c, o.precision), s_with_tail_bound(n, c, o.precision, kClosedFormHead),
             sparse_psum(n));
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
    s.rows.push_back(row(2 * j, Quantity::point(nq(a), precision), Quantity::point(nq(b) - 1, precision), {}));
    s.lemma_pairs.emplace_back(a, b);
    Quantity l = Quantity::of(harmonic_range(a, b, precision));
    if (b - a <= 200) {  // exact sum: small ranges are decided exactly (while the sum stays small)
      mpq_class exact = 0;
      for (std::uint64_t i = a; i <= b; ++i) exact += 1 / nq(i);
      l.exact = exact;
    }
    const Real rhs = Real(1 / nq(a), precision) + log(Real(nq(b), precision)) - log(Real(nq(a), precision));
    const Quantity r = a == b ? Quantity::point(1 / nq(a), precision) : Quantity::of(rhs);
    s.rows.push_back(row(2 * j + 1, l, r, {}));
    ++j;
  }
  return s;
}

std::vector<std::pair<std::uint64_t, std::uint64_t>> consecutive_runs(const std::vector<std::uint64_t>& ns) {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> runs;
  for (std::uint64_t n : ns) {
    if (!runs.empty() && runs.back().second + 1 == n) runs.back().second = n;
    else runs.emplace_back(n, n);
  }
  return runs;
}

std::string format_n_grid(const std::vector<std::uint64_t>& ns) {
  std::string out;
  for (const auto& [first, last] : consecutive_runs(ns)) {
    if (!out.empty()) out += ",";
    if (last >= first + 2) out += std::to_string(first) + ".." + std::to_string(last);
    else for (std::uint64_t v = first; v <= last; ++v) out += (v == first ? "" : ",") + std::to_string(v);
  }
  return out;
}

const char* row_verdict_name(const RateSeries& s, Verdict v) { return s.claims ? verdict_name(v) : "value"; }

std::vector<VerdictRun> merge_runs(const RateSeries& s) {
  std::vector<VerdictRun> runs;
  for (const auto& r : s.rows) {
    const bool extends = !runs.empty() && s.theorem != "lemma2" && (!s.claims || runs.back().verdict == r.verdict);
    if (!extends) runs.push_back(VerdictRun{r.n, r.n, r.verdict, {}});
    runs.back().last = r.n;
    runs.back().points.push_back(r.n);
  }
  return runs;
}

std::string rate_file_name(const RateSeries& s) {
  auto token = [](std::string t) {
    for (char& ch : t)
      if (ch == '/') ch = '_';
    return t;
  };
  // A c with a long text (gamma read from a long decimal) would exceed the file system's
  // 255-byte names: its first 40 characters and a digest of the whole keep names short and distinct.
  std::string ratio = token(s.ratio);
  if (ratio.size() > 64) ratio = ratio.substr(0, 40) + "-" + sha256_hex(s.ratio).substr(0, 16);
  return s.theorem + "-" + token(s.form) + (s.ratio == "-" ? "" : "-c" + ratio) + ".json";
}

Json rate_certificate_json(const RateSeries& s, unsigned precision, const std::string& file, bool with_terms) {
  Json rows = Json::array();
  for (const auto& r : s.rows) {
    Json j = s.theorem == "lemma2" ? lemma_key(s, r.n) : Json{{"n", r.n}};
    if (r.scale != 0) j["scale"] = r.scale;
    j["lhs"] = interval_json(r.lhs);
    j["rhs"] = interval_json(r.rhs);
    j["verdict"] = row_verdict_name(s, r.verdict);
    if (s.theorem != "lemma2" && s.rows.size() <= kTermsMaxRows && with_terms) {
      Json terms = Json::object();
      for (const auto& [name, value] : r.terms) terms[name] = scaled_json(value.value, value.scale);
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
  for (const auto& run : merge_runs(s)) {
    // The hull of the run's rows, each brought to the run's largest scale.
    std::uint64_t scale = 0;
    for (std::size_t j = i; j < s.rows.size() && s.rows[j].n <= run.last; ++j) scale = std::max(scale, s.rows[j].scale);
    std::optional<RatInterval> lhs, rhs;
    auto hull = [](std::optional<RatInterval>& h, const RatInterval& e) {
      h = h ? RatInterval{std::min(h->lo, e.lo), std::max(h->hi, e.hi)} : e;
    };
    for (; i < s.rows.size() && s.rows[i].n <= run.last; ++i) {
      hull(lhs, rescale_bounded(s.rows[i].lhs, scale - s.rows[i].scale));
      hull(rhs, rescale_bounded(s.rows[i].rhs, scale - s.rows[i].scale));
    }
    Json n = run.points.size() == 1 ? Json(run.first) : Json(format_n_grid(run.points));
    Json params{{"gamma_beta", s.ratio}, {"n", n}, {"points", run.points.size()}, {"form", s.form}};
    if (s.theorem == "lemma2") params = lemma_key(s, s.rows[i - 1].n);
    Json row{{"theorem", s.theorem}, {"params", params}, {"verdict", row_verdict_name(s, run.verdict)}};
    if (scale != 0) row["scale"] = scale;
    row["lhs"] = interval_json(*lhs);
    row["rhs"] = interval_json(*rhs);
    row["file"] = file;
    out.push_back(row);
  }
  return out;
}

}  // namespace ttql
