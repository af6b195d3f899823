// The files of a pair run: one certificate per instance and per rates series, the Coq scripts
// (with --coq) and summary.json, last.
#pragma once
#include <string>
#include <vector>

#include "ttql/pipeline/certify_pair.hpp"

namespace ttql {

// Fills result.files, result.summary and result.warnings from result.instances and
// result.rates; `skipped` lists the checks not made; with options.coq also pair.v and the
// rates' Coq scripts (io/coq_pair).
void add_pair_documents(PairResult& result, const MdpPair& pair, const std::string& sha256, const CertifyOptions& options,
                        const Json& skipped);

}  // namespace ttql
