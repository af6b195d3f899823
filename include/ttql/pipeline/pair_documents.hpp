// The files of a pair run: one certificate per instance and per rates series, the Coq scripts
// (with --coq) and summary.json, last.
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "ttql/pipeline/certify_pair.hpp"
#include "ttql/results/corner_cube.hpp"
#include "ttql/results/prop1_instances.hpp"

namespace ttql {

// What the Coq scripts of a pair are written from.
struct PairCoqInputs {
  const CornerCube& cube;
  std::vector<std::pair<std::string, std::size_t>> qstar_files;  // each qstar certificate and its cube.distinct index
  const std::vector<Prop1Decision>& prop1;
  const PairDistances& distances;
  RatInterval delta;
};

// Fills result.files, result.summary and result.warnings from result.instances and
// result.rates; `skipped` lists the checks not made; `coq` (null without --coq) adds the scripts.
void add_pair_documents(PairResult& result, const MdpPair& pair, const std::string& sha256, const CertifyOptions& options,
                        const Json& skipped, const PairCoqInputs* coq);

}  // namespace ttql
