#include "ttql/mdp/random_mdp.hpp"

#include <algorithm>
#include <random>
#include <sstream>
#include <stdexcept>

#include "random_parts.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/core/errors.hpp"

namespace ttql {
namespace random_parts {

void check_spec(const RandomPairSpec& spec) {
  const Rational& g = spec.gamma;
  const Rational& d = spec.distance;
  if (g < 0 || g >= 1) throw std::invalid_argument("gamma must be in [0, 1)");
  if (d < 0 || d > 1) throw std::invalid_argument("the distance must be in [0, 1]");
  const bool all = spec.differ == "all";
  if (!all && spec.differ != "gamma" && spec.differ != "r" && spec.differ != "P")
    throw std::invalid_argument("differ must be gamma, r, P or all");
  if ((all || spec.differ == "gamma") && d > g)
    throw std::invalid_argument("the source's gamma is gamma - d: the distance must be at most gamma");
}

}  // namespace random_parts

namespace {

using namespace random_parts;

using DenseRow = std::vector<Rational>;

// canonical = false reproduces the committed examples byte for byte: their P perturbation
// mixed in rows of non-canonical fractions, and GMP's arithmetic on those keeps a common
// factor in some results, which to_decimal_string then prints with a trailing zero.
DenseRow random_row(Rng& rng, std::size_t states, bool canonical = true) {
  std::vector<std::uint64_t> w(states);
  std::uint64_t total = 0;
  for (auto& x : w) total += (x = rng.uniform(1, 1000));
  std::vector<std::uint64_t> units(states);
  std::uint64_t used = 0;
  for (std::size_t j = 0; j < states; ++j) used += (units[j] = w[j] * kProbabilityUnits / total);
  for (std::size_t j = 0; used < kProbabilityUnits; j = (j + 1) % states, ++used) ++units[j];
  DenseRow p(states);
  for (std::size_t j = 0; j < states; ++j) {
    // Set directly: Boost's two-argument constructor would canonicalize.
    mpq_set_ui(p[j].backend().data(), static_cast<unsigned long>(units[j]), kProbabilityUnits);
    if (canonical) canonicalize(p[j]);
  }
  return p;
}

Mdp to_mdp(const Rational& gamma, std::vector<Rational> reward, const std::vector<DenseRow>& rows, std::size_t S,
           std::size_t A) {
  Mdp m;
  m.states = S;
  m.actions = A;
  m.gamma = gamma;
  m.reward = std::move(reward);
  for (const auto& dense : rows) {
    std::vector<Transition> row;
    for (std::size_t j = 0; j < S; ++j) {
      Rational p = dense[j];
      canonicalize(p);
      if (p != 0) row.push_back(Transition{j, p});
    }
    m.rows.push_back(std::move(row));
  }
  return m;
}

struct Dense {
  Rational gamma;
  std::vector<Rational> reward;
  std::vector<DenseRow> rows;
};

void write_mdp(std::ostringstream& o, const Dense& m, std::size_t S, std::size_t A) {
  o << "{\"gamma\": \"" << to_decimal_string(m.gamma) << "\",\n  \"reward\": [";
  for (std::size_t s = 0; s < S; ++s) {
    o << (s ? ",\n   [" : "\n   [");
    for (std::size_t a = 0; a < A; ++a) o << (a ? "," : "") << to_decimal_string(m.reward[s * A + a]);
    o << "]";
  }
  o << "],\n  \"transition\": [";
  for (std::size_t s = 0; s < S; ++s) {
    o << (s ? ",\n   [" : "\n   [");
    for (std::size_t a = 0; a < A; ++a) {
      o << (a ? ",\n    [" : "\n    [");
      const DenseRow& row = m.rows[s * A + a];
      for (std::size_t j = 0; j < S; ++j) o << (j ? "," : "") << to_decimal_string(row[j]);
      o << "]";
    }
    o << "]";
  }
  o << "]}";
}


// The target and the source exactly as drawn.
std::pair<Dense, Dense> generate(const RandomPairSpec& spec) {
  check_spec(spec);
  const Rational& g = spec.gamma;
  const Rational& d = spec.distance;
  const bool all = spec.differ == "all";
  const std::size_t S = spec.states, A = spec.actions;
  Rng rng(spec.seed);
  Dense target{g, {}, {}};
  for (std::size_t i = 0; i < S * A; ++i) {
    target.reward.emplace_back(static_cast<unsigned long>(rng.uniform(0, kRewardUnits)), kRewardUnits);
    canonicalize(target.reward.back());
    target.rows.push_back(random_row(rng, S));
  }
  Dense source = target;
  if (spec.differ == "gamma" || all) source.gamma = g - d;
  if (spec.differ == "r" || all)
    for (auto& r : source.reward) {
      r += rng.uniform(0, 1) ? d : Rational(-d);
      if (r < 0) r = 0;
      if (r > 1) r = 1;
    }
  if (spec.differ == "P" || all)
    for (auto& row : source.rows) {
      const DenseRow q = random_row(rng, S, false);
      for (std::size_t j = 0; j < S; ++j) row[j] = (1 - d) * row[j] + d * q[j];
    }
  return {std::move(target), std::move(source)};
}

}  // namespace

void write_random_pair(std::ostream& out, const RandomPairSpec& spec) {
  if (spec.successors == 0) {
    out << random_pair_document(spec);
    return;
  }
  check_spec(spec);
  if (spec.successors > spec.states || spec.successors > kMaxSuccessors)
    throw std::invalid_argument("successors must be at most the number of states and at most " + std::to_string(kMaxSuccessors));
  write_sparse_pair(out, spec);
}

MdpPair random_pair(const RandomPairSpec& spec) {
  auto [target, source] = generate(spec);
  MdpPair pair;
  pair.name = spec.name;
  pair.source = to_mdp(source.gamma, std::move(source.reward), source.rows, spec.states, spec.actions);
  pair.target = to_mdp(target.gamma, std::move(target.reward), target.rows, spec.states, spec.actions);
  return pair;
}

std::string random_pair_document(const RandomPairSpec& spec) {
  const auto [target, source] = generate(spec);
  std::ostringstream doc;
  doc << "{\"format\": \"ttql-mdp-pair/1\", \"name\": \"" << spec.name << "\",\n \"source\": ";
  write_mdp(doc, source, spec.states, spec.actions);
  doc << ",\n \"target\": ";
  write_mdp(doc, target, spec.states, spec.actions);
  doc << "}\n";
  return doc.str();
}

MdpPair coin_flip_pair(std::size_t states, std::size_t actions, const Rational& gamma) {
  TTQL_EXPECT(states >= 3 && actions >= 1 && gamma >= 0 && gamma < 1, "coin-flip pair: bad size or gamma");
  Mdp m;
  m.states = states;
  m.actions = actions;
  m.gamma = gamma;
  for (std::size_t s = 0; s < states; ++s)
    for (std::size_t a = 0; a < actions; ++a) {
      if (s < 2) {
        m.reward.push_back(s == 1 ? 1 : 0);
        m.rows.push_back({Transition{s, 1}});
      } else {
        m.reward.push_back(Rational(1, 2));
        m.rows.push_back({Transition{0, Rational(1, 2)}, Transition{1, Rational(1, 2)}});
      }
    }
  MdpPair p;
  p.name = "coin-flip-" + std::to_string(states) + "x" + std::to_string(actions) + "-g" + to_decimal_string(gamma);
  p.source = m;
  p.target = std::move(m);
  return p;
}

}  // namespace ttql
