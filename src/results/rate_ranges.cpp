#include "ttql/results/rate_ranges.hpp"

#include <mpfr.h>

#include "ttql/core/errors.hpp"

namespace ttql {

// The hull of the open range's enclosures, unscaled, in MPFR (no rational per n).
struct OpenRange {
  std::uint64_t first, last;
  Verdict verdict;
  Quantity first_lhs, first_rhs;  // a range that stays one n is written from these
  mpfr_t lo[2], hi[2];            // [0]: lhs, [1]: rhs
  mpfr_t scratch[4];              // for value_range_stays_narrow, not allocated per n
  OpenRange(std::uint64_t n, Verdict v, const Quantity& l, const Quantity& r)
      : first(n), last(n), verdict(v), first_lhs(l), first_rhs(r) {
    for (auto& x : scratch) mpfr_init2(x, 64);
    const Quantity* sides[2] = {&l, &r};
    for (int i = 0; i < 2; ++i) {
      mpfr_init2(lo[i], static_cast<mpfr_prec_t>(sides[i]->real.precision()));
      mpfr_init2(hi[i], static_cast<mpfr_prec_t>(sides[i]->real.precision()));
      mpfr_set(lo[i], sides[i]->real.lo(), MPFR_RNDD), mpfr_set(hi[i], sides[i]->real.hi(), MPFR_RNDU);
    }
  }
  OpenRange(const OpenRange&) = delete;
  OpenRange& operator=(const OpenRange&) = delete;
  ~OpenRange() { mpfr_clears(lo[0], hi[0], lo[1], hi[1], scratch[0], scratch[1], scratch[2], scratch[3], nullptr); }
};

namespace {

// A series of values closes its range before the hull grows wider than 2^-8 of its largest
// magnitude: a choice of where rows end, not a claim (every n's value lies in its row's hull).
bool value_range_stays_narrow(OpenRange& o, const Quantity& v) {
  mpfr_ptr lo = o.scratch[0], hi = o.scratch[1], width = o.scratch[2], limit = o.scratch[3];
  mpfr_min(lo, o.lo[0], v.real.lo(), MPFR_RNDD), mpfr_max(hi, o.hi[0], v.real.hi(), MPFR_RNDU);
  mpfr_sub(width, hi, lo, MPFR_RNDU);
  mpfr_abs(limit, mpfr_cmpabs(hi, lo) >= 0 ? hi : lo, MPFR_RNDD);
  mpfr_div_2ui(limit, limit, 8, MPFR_RNDD);
  return mpfr_lessequal_p(width, limit);
}

}  // namespace

Verdict point_verdict(const Quantity& lhs, const Quantity& rhs) {
  if (lhs.exact && rhs.exact) return *lhs.exact <= *rhs.exact ? Verdict::holds : Verdict::violated;
  if (mpfr_lessequal_p(lhs.real.hi(), rhs.real.lo())) return Verdict::holds;
  if (mpfr_greater_p(lhs.real.lo(), rhs.real.hi())) return Verdict::violated;
  return Verdict::undecided;
}

void add_rate_point(RateSeries& s, std::uint64_t n, const Quantity& lhs, const Quantity& rhs, const RateTerms& terms) {
  TTQL_EXPECT((s.rows.empty() || s.rows.back().last < n) && (!s.open || s.open->last < n), "n must increase");
  if (n <= kSingleRowMaxN) {
    close_rate_rows(s);
    RateRow r = make_rate_row(n, lhs, rhs, terms);
    if (!s.claims) r.verdict = Verdict::holds;  // a value: written "value"
    s.rows.push_back(std::move(r));
    return;
  }
  const Verdict v = s.claims ? point_verdict(lhs, rhs) : Verdict::holds;
  OpenRange* o = s.open.get();
  if (o && o->last + 1 == n && o->verdict == v && (s.claims || value_range_stays_narrow(*o, lhs))) {
    const Quantity* sides[2] = {&lhs, &rhs};
    for (int i = 0; i < 2; ++i) {
      if (mpfr_less_p(sides[i]->real.lo(), o->lo[i])) mpfr_set(o->lo[i], sides[i]->real.lo(), MPFR_RNDD);
      if (mpfr_greater_p(sides[i]->real.hi(), o->hi[i])) mpfr_set(o->hi[i], sides[i]->real.hi(), MPFR_RNDU);
    }
    o->last = n;
    return;
  }
  close_rate_rows(s);
  s.open = std::make_shared<OpenRange>(n, v, lhs, rhs);
}

void close_rate_rows(RateSeries& s) {
  if (!s.open) return;
  const OpenRange& o = *s.open;
  RateRow r;
  if (o.first == o.last) {
    r = make_rate_row(o.first, o.first_lhs, o.first_rhs, {});
  } else {
    const unsigned p = o.first_lhs.real.precision();
    const Quantity l = Quantity::of(Real::from_endpoints(o.lo[0], o.hi[0], p));
    const Quantity h = Quantity::of(Real::from_endpoints(o.lo[1], o.hi[1], p));
    r.n = o.first;
    r.last = o.last;
    r.scale = row_scale({&l, &h});
    r.lhs = bounded_enclosure(l, r.scale);
    r.rhs = bounded_enclosure(h, r.scale);
    r.verdict = o.verdict;
  }
  if (!s.claims) r.verdict = Verdict::holds;
  s.rows.push_back(std::move(r));
  s.open.reset();
}

}  // namespace ttql
