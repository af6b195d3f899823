// What the dense and the sparse generators of random pairs share (random_mdp.cpp,
// random_sparse_pair.cpp). Private to src/mdp/.
#pragma once
#include <cstdint>
#include <ostream>
#include <random>

#include "ttql/mdp/random_mdp.hpp"

namespace ttql::random_parts {

// Uniform integer in [lo, hi] by rejection from the engine's raw output.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  std::uint64_t uniform(std::uint64_t lo, std::uint64_t hi) {
    const std::uint64_t span = hi - lo + 1;
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
    std::uint64_t x;
    do x = engine_();
    while (x >= limit);
    return lo + x % span;
  }

 private:
  std::mt19937_64 engine_;
};

constexpr std::uint64_t kProbabilityUnits = 10000;  // probabilities are multiples of 1e-4
constexpr std::uint64_t kRewardUnits = 1000;        // rewards are multiples of 1e-3 in [0, 1]

// Throws std::invalid_argument naming the first field of `spec` out of its range.
void check_spec(const RandomPairSpec& spec);

// Writes the sparse pair of `spec` (spec.successors > 0) as it is drawn, row by row.
void write_sparse_pair(std::ostream& out, const RandomPairSpec& spec);

}  // namespace ttql::random_parts
