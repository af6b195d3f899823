#include "ttql/pipeline/pair_rates.hpp"

#include <algorithm>

#include "ttql/core/rational.hpp"
#include "ttql/documents/pair_headline.hpp"

namespace ttql {

std::vector<PairRates> decide_pair_rates(const MdpPair& pair, const CubeMdp& target, const RatInterval& delta,
                                         const CertifyOptions& options, std::vector<SkippedCheck>& skipped, std::ostream* progress) {
  std::vector<std::pair<Rational, std::string>> betas{{1, "1"}};
  // MNE(Q_0 = 0) = max |Q2*|; beta* = Delta / MNE, rounded up (a larger beta* is a weaker hypothesis).
  Rational mne_lo = 0;
  for (std::size_t i = 0; i < target.cert.size(); ++i) {
    const RatInterval e = target.cert.enclosure(i);
    mne_lo = std::max(mne_lo, e.lo > 0 ? e.lo : e.hi < 0 ? Rational(-e.hi) : Rational(0));
  }
  if (mne_lo > 0) betas.emplace_back(decimal_at_least(delta.hi / mne_lo, 3), "delta/mne(0)");
  for (const auto& b : options.extra_betas) betas.emplace_back(b, "given");
  const std::vector<std::uint64_t> ns = parse_n_range(options.rates_n);
  RatesOptions ro;
  ro.precision = options.rates_precision;
  ro.pairs = pair.target.real_pairs();  // the corrected Theorem 1: |S||A| (real pairs) and the range of gamma max_a Q*
  const auto [r_min, r_max] = std::minmax_element(pair.target.reward.begin(), pair.target.reward.end());
  ro.range = pair.target.gamma * (*r_max - *r_min) / (1 - pair.target.gamma);
  std::vector<PairRates> out;
  std::vector<Rational> seen;
  for (const auto& [beta, origin] : betas) {
    const Rational c = pair.target.gamma * beta;
    if (std::find(seen.begin(), seen.end(), c) != seen.end()) continue;  // same c, same instances
    seen.push_back(c);
    if (c > rational_from_u64(kMaxRatesC)) {  // the rates certificates' range (docs/rates.md)
      skipped.push_back(SkippedCheck{kSkippedRates + origin,
                                     "c = gamma * beta* is above 10^15, the largest the rates certificates take"});
      if (progress) *progress << "ttql-certify: rates results for beta* " << origin << " skipped: c above 10^15\n";
      continue;
    }
    for (auto& series : decide_rates(DiscountedRatios{c, {}}, ns, ro)) out.push_back(PairRates{std::move(series), origin});
  }
  if (progress) *progress << "ttql-certify: rates results decided for " << betas.size() << " values of beta*\n";
  return out;
}

}  // namespace ttql
