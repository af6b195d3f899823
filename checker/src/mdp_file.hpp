// The checker's own reading of a ttql-mdp-pair/1 file (docs/input-format.md).
#pragma once
#include <string>

#include "exact.hpp"

namespace chk {

struct PairFile {
  std::string sha256, name;  // name: the document's "name" or the file's stem
  Mdp source, target;
  // Computed once at load: which components the two MDPs share, and their distances.
  bool same_P = false, same_r = false, same_gamma = false;
  mpq_class reward_distance, induced_distance, entrywise_distance;
};

// Validates the pair file's bytes; rows are divided by their sums iff `normalize`, otherwise
// each must sum to exactly 1. malformed() on any violation of the input rules.
PairFile load_pair(const std::string& bytes, const std::string& path, bool normalize);

}  // namespace chk
