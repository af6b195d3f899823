// ttql-gen-pair: seeded random MDP pairs in the paper's experimental setting
// (|S| = |A| = 50 by default): a target M0 and a source that differs from it in gamma,
// r, P, or all three, by a chosen distance. Every number is written as exact decimal
// text, so the pair is the same on every machine for the same arguments.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "ttql/rational.hpp"

namespace {

// Uniform integer in [lo, hi] from mt19937_64, by rejection: the standard library's
// distributions are not specified bit for bit, the engine is.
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

struct Model {
  mpq_class gamma;
  std::vector<mpq_class> reward;            // S*A
  std::vector<std::vector<mpq_class>> row;  // S*A rows of S entries
};

std::vector<mpq_class> random_row(Rng& rng, std::size_t states) {
  std::vector<std::uint64_t> w(states);
  std::uint64_t total = 0;
  for (auto& x : w) total += (x = rng.uniform(1, 1000));
  std::vector<std::uint64_t> units(states);
  std::uint64_t used = 0;
  for (std::size_t j = 0; j < states; ++j) used += (units[j] = w[j] * kProbabilityUnits / total);
  for (std::size_t j = 0; used < kProbabilityUnits; j = (j + 1) % states, ++used) ++units[j];
  std::vector<mpq_class> p(states);
  for (std::size_t j = 0; j < states; ++j) p[j] = mpq_class(static_cast<unsigned long>(units[j]), kProbabilityUnits);
  return p;
}

Model random_model(Rng& rng, std::size_t S, std::size_t A, const mpq_class& gamma) {
  Model m;
  m.gamma = gamma;
  for (std::size_t i = 0; i < S * A; ++i) {
    m.reward.emplace_back(static_cast<unsigned long>(rng.uniform(0, kRewardUnits)), kRewardUnits);
    m.row.push_back(random_row(rng, S));
  }
  for (auto& r : m.reward) r.canonicalize();
  for (auto& row : m.row)
    for (auto& p : row) p.canonicalize();
  return m;
}

std::string write_mdp(const Model& m, std::size_t S, std::size_t A) {
  std::ostringstream o;
  o << "{\"gamma\": \"" << ttql::to_decimal_string(m.gamma) << "\",\n  \"reward\": [";
  for (std::size_t s = 0; s < S; ++s) {
    o << (s ? ",\n   [" : "\n   [");
    for (std::size_t a = 0; a < A; ++a) o << (a ? "," : "") << ttql::to_decimal_string(m.reward[s * A + a]);
    o << "]";
  }
  o << "],\n  \"transition\": [";
  for (std::size_t s = 0; s < S; ++s) {
    o << (s ? ",\n   [" : "\n   [");
    for (std::size_t a = 0; a < A; ++a) {
      o << (a ? ",\n    [" : "\n    [");
      const auto& row = m.row[s * A + a];
      for (std::size_t j = 0; j < S; ++j) o << (j ? "," : "") << ttql::to_decimal_string(row[j]);
      o << "]";
    }
    o << "]";
  }
  o << "]}";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ttql-gen-pair: seeded random MDP pair (target M0, source differing by a distance)"};
  std::uint64_t seed = 1;
  std::size_t states = 50, actions = 50;
  std::string differ = "gamma", distance_text = "0.05", gamma_text = "0.9", name, out;
  app.add_option("--seed", seed, "seed of the mt19937_64 engine (default 1)");
  app.add_option("--states", states, "number of states (default 50)")->check(CLI::Range(1, 100000));
  app.add_option("--actions", actions, "number of actions (default 50)")->check(CLI::Range(1, 1000));
  app.add_option("--gamma", gamma_text, "discount factor of the target, a decimal (default 0.9)");
  app.add_option("--differ", differ, "gamma: source gamma = target gamma - d; r: each reward moved by +-d "
                                     "(clamped to [0,1]); P: source rows = (1-d) P + d Q, Q random; all: all three")
      ->check(CLI::IsMember({"gamma", "r", "P", "all"}));
  app.add_option("--distance", distance_text, "the distance d, a decimal in [0,1] (default 0.05)");
  app.add_option("--name", name, "the pair's name (default gen-<differ>-<d>-s<seed>)");
  app.add_option("--out", out, "output file (default stdout)");
  CLI11_PARSE(app, argc, argv);
  std::string why;
  auto d = ttql::parse_rational(distance_text, why);
  auto g = ttql::parse_rational(gamma_text, why);
  if (!d || *d < 0 || *d > 1 || !g || *g < 0 || *g >= 1) {
    std::cerr << "ttql-gen-pair: --distance must be in [0,1] and --gamma in [0,1)\n";
    return 2;
  }
  if (name.empty()) name = "gen-" + differ + "-" + distance_text + "-s" + std::to_string(seed);
  Rng rng(seed);
  Model target = random_model(rng, states, actions, *g);
  Model source = target;
  const bool all = differ == "all";
  if (differ == "gamma" || all) {
    source.gamma = *g - *d;
    if (source.gamma < 0) source.gamma = 0;
  }
  if (differ == "r" || all)
    for (auto& r : source.reward) {
      r += rng.uniform(0, 1) ? *d : mpq_class(-*d);
      if (r < 0) r = 0;
      if (r > 1) r = 1;
    }
  if (differ == "P" || all)
    for (auto& row : source.row) {
      auto q = random_row(rng, states);
      for (std::size_t j = 0; j < states; ++j) row[j] = (1 - *d) * row[j] + *d * q[j];
    }
  std::ostringstream doc;
  doc << "{\"format\": \"ttql-mdp-pair/1\", \"name\": \"" << name << "\",\n \"source\": " << write_mdp(source, states, actions)
      << ",\n \"target\": " << write_mdp(target, states, actions) << "}\n";
  if (out.empty()) std::cout << doc.str();
  else {
    std::ofstream f(out, std::ios::binary);
    f << doc.str();
    if (!f) {
      std::cerr << "ttql-gen-pair: cannot write " << out << "\n";
      return 2;
    }
  }
  return 0;
}
