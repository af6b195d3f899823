#include "ttql/documents/pair_documents.hpp"

#include "ttql/core/parallel.hpp"
#include "ttql/documents/pair_certificates.hpp"
#include "ttql/documents/rate_documents.hpp"
#include "ttql/documents/pair_headline.hpp"
#include "ttql/paper/paper_results.hpp"

namespace ttql {
namespace {

Json assumptions_json(const MdpPair& pair) {
  const bool unit_rewards = rewards_in_unit_interval(pair.source) && rewards_in_unit_interval(pair.target);
  return Json{{"rewards_in_unit_interval", Json{{"source", rewards_in_unit_interval(pair.source)},
                                                {"target", rewards_in_unit_interval(pair.target)}}},
              {"affects", unit_rewards ? Json::array()
                                       : Json::array({"thm1: the paper's Hoeffding step assumes rewards in [0,1]; "
                                                      "its bound is not covered for this pair"})},
              {"unaffected", Json::array({"qstar", "delta", "prop1", "prop1.chain", "prop1.step"})}};
}

}  // namespace

std::string unit_reward_warning(const MdpPair& pair, bool source_used) {
  if ((!source_used || rewards_in_unit_interval(pair.source)) && rewards_in_unit_interval(pair.target)) return "";
  return "rewards outside [0, 1] (the paper's standing assumption, used by Theorem 1's Hoeffding step): "
         "Theorem 1's bound is not covered for this pair";
}

PairDocuments pair_documents(const MdpPair& pair, const std::vector<Instance>& instances, const std::vector<PairRates>& rates,
                             const PairRun& run) {
  const CertHeader header{run.input_sha256, pair.name, pair.normalized};
  PairDocuments out;
  if (const std::string w = unit_reward_warning(pair); !w.empty()) out.warnings.push_back(w);
  for (const Instance& in : instances) out.certificates.push_back(pair_certificate(in));
  // Rendered on every core: a 10^6-state pair's qstar documents are 400 MB of text each.
  std::vector<std::string> texts(out.certificates.size());
  parallel_for(texts.size(), default_workers(),
               [&](std::size_t i) { texts[i] = certificate_text(header, out.certificates[i]); });
  for (std::size_t i = 0; i < texts.size(); ++i) out.files.emplace_back(out.certificates[i].file, std::move(texts[i]));
  Json rate_rows = Json::array();
  std::vector<RateSeries> decided_series;
  for (const auto& [series, origin] : rates) {
    const std::string file = rate_file_name(series);
    Json cert = rate_certificate_json(series, run.rates_precision, file, false);  // keep certs/ small
    cert["params"]["beta_star"] = origin;
    // The pair's input, after "tool": a checker re-derives beta* from this pair (spec rule 13).
    Json with_input;
    for (auto& [key, value] : cert.items()) {
      with_input[key] = std::move(value);
      if (key == "tool")
        with_input["input"] = Json{{"sha256", run.input_sha256}, {"name", pair.name}, {"normalized", pair.normalized}};
    }
    out.files.emplace_back(file, dump_document(with_input));
    for (auto row : rate_summary_rows(series, file)) {
      row["params"]["beta_star"] = origin;
      rate_rows.push_back(row);
    }
    decided_series.push_back(series);
  }
  Json extra{{"assumptions", assumptions_json(pair)}};
  if (pair.normalized)  // what --normalize did, which the checker re-derives from the pair file
    extra["normalization"] = Json{{"rows_rescaled", pair.normalization.rows_rescaled},
                                  {"largest_deviation", to_rational_string(pair.normalization.largest_deviation)},
                                  {"tolerance", to_rational_string(pair.normalization.tolerance)}};
  if (pair.source.ragged()) {  // states with fewer choices, padded by exact aliases
    std::size_t fewer = 0;
    for (std::size_t s = 0; s < pair.source.states; ++s) fewer += pair.source.choices(s) < pair.source.actions;
    extra["choices"] = Json{{"states_with_fewer", fewer},
                            {"real_pairs", pair.source.real_pairs()},
                            {"padded_pairs", pair.source.pairs()}};
  }
  Json summary = summary_json(header, out.certificates, extra);
  // The headline counts cover every decided instance, the rates rows included; by scope, the
  // pair's own instances apart from the paper's rates results (pair + paper = counts).
  auto counts = [](const ResultTally& t) {
    return Json{{"holds", t.holds}, {"violated", t.violated}, {"undecided", t.undecided}};
  };
  summary["counts"] = counts(total_tally(tally_results(instances, decided_series)));
  if (run.rates) summary["rates_n_evaluated"] = format_n_grid(parse_n_range(run.rates_n));
  summary["rates"] = rate_rows;
  if (!run.skipped.empty()) {
    Json skipped = Json::array();
    for (const SkippedCheck& s : run.skipped) skipped.push_back(Json{{"check", s.check}, {"reason", s.reason}});
    summary["skipped"] = skipped;
  }
  // counts_by_scope and coverage right after counts, where a reader looks first.
  for (auto& [key, value] : summary.items()) {
    out.summary[key] = value;
    if (key != "counts") continue;
    out.summary["counts_by_scope"] = Json{{"pair", counts(total_tally(tally_results(instances, {})))},
                                          {"paper", counts(total_tally(tally_results({}, decided_series)))}};
    out.summary["coverage"] = summary_coverage(summary);
  }
  return out;
}

}  // namespace ttql
