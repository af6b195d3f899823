// The per-pair Coq development pair.v (docs/coq.md, "Per-pair developments"): the two MDPs
// stated once as integer rows, one Q-table per qstar certificate proven within a radius of
// Q* that Coq computes (the exact residual, by vm_compute), Delta enclosed from two of them,
// and one theorem per decided delta / prop1 / prop1.chain / prop1.step verdict, stated with
// proofs/Chain.v's definitions about Qstar of those MDPs. Nothing but the data and the
// Q-tables is copied from the certificates: radii, Delta, norms and distances are computed
// in Coq, so a wrong verdict, data entry or table entry makes coqc fail.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "ttql/coq/coq_export.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/documents/certificate.hpp"

namespace ttql {

// `instances` are the pair's certificates as certify_pair builds them (theorem, params,
// details, verdict, file); the qstar ones must cover every corner a verdict names (each
// corner in some `same_mdp_as`), otherwise std::logic_error. The script's not_covered
// lists the undecided verdicts (which get no theorem).
CoqScript coq_pair_development(const MdpPair& pair, const std::vector<Certificate>& instances);

// The largest pair.v written: |S| * |A| * |S| transition entries per MDP. The 50x50 pairs have
// 125,000, the largest measured: up to 2.6 min of CPU and 2.1 GB when r, P and gamma all differ
// (8 Q-tables; docs/coq.md, "Measured"). coqc's time and memory grow linearly with the data.
inline constexpr std::size_t kCoqPairMaxEntries = 125000;

// Why --coq refuses a pair whose states have different numbers of choices (Mdp::ragged):
// pair.v states the MDPs as rectangular integer rows, and its tests read them against the
// JSON's rows; the padded aliases are in neither.
inline constexpr const char* kCoqRaggedRefusal =
    "the pair's states have different numbers of choices (a ragged pair), which the Coq export does not state; "
    "certify it without --coq (ttql-check re-verifies it), or give every state the same number of choices";

// Everything `ttql-certify PAIR --coq` writes (UsageError kCoqRaggedRefusal for a ragged pair): pair.v (unless the pair has more than
// kCoqPairMaxEntries transition entries), then the script of each rates series that has one
// (coq_rates). Appends them to `files`, and to `notes` what got no Coq proof and why.
void add_pair_coq_scripts(const MdpPair& pair, const std::vector<Certificate>& instances,
                          const std::vector<const RateSeries*>& rates,
                          std::vector<std::pair<std::string, std::string>>& files, std::vector<std::string>& notes);

}  // namespace ttql
