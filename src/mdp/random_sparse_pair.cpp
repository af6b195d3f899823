// Sparse random pairs (ttql-gen-pair --successors K), written while drawn: no MDP is held in
// memory, so 10^6-state files cost O(one row).
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "random_parts.hpp"
#include "ttql/core/rational.hpp"

namespace ttql::random_parts {
namespace {

bool is_decimal(const Rational& x) {
  Integer den = denominator(x);
  mpz_remove(den.backend().data(), den.backend().data(), Integer(2).backend().data());
  mpz_remove(den.backend().data(), den.backend().data(), Integer(5).backend().data());
  return den == 1;
}

// x as JSON: a decimal number when it has one, else the string "P/Q".
std::string number_text(const Rational& x) {
  return is_decimal(x) ? to_decimal_string(x) : "\"" + to_rational_string(x) + "\"";
}

// units / 10^places as the shortest decimal text (to_decimal_string's, without GMP).
void append_decimal(std::string& out, std::uint64_t units, int places) {
  std::uint64_t scale = 1;
  for (int k = 0; k < places; ++k) scale *= 10;
  out += std::to_string(units / scale);
  std::uint64_t rest = units % scale;
  if (rest == 0) return;
  std::string digits = std::to_string(rest);
  digits.insert(0, static_cast<std::size_t>(places) - digits.size(), '0');
  while (digits.back() == '0') digits.pop_back();
  out += '.';
  out += digits;
}

// d = numerator / 10^places when d is a short decimal (then the source's numbers need no GMP).
struct ShortDistance {
  bool usable = false;
  std::uint64_t numerator = 0, scale = 1;
  int places = 0;
};
ShortDistance short_distance(const Rational& d) {
  ShortDistance r;
  for (int k = 0; k <= 9; ++k, r.scale *= 10) {
    if (mpz_divisible_p(Integer(numerator(d) * r.scale).backend().data(), mpq_denref(d.backend().data()))) {
      r.usable = true;
      r.places = k;
      r.numerator = Integer(numerator(d) * r.scale / denominator(d)).convert_to<unsigned long>();
      return r;
    }
  }
  return r;
}

// One sparse row: K sorted distinct successors and their probabilities in 10^-4 units.
struct SparseRow {
  std::vector<std::size_t> next;
  std::vector<std::uint64_t> units;
};

void sparse_weights_to_units(Rng& rng, std::size_t k, std::vector<std::uint64_t>& units) {
  std::vector<std::uint64_t> w(k);
  std::uint64_t total = 0;
  for (auto& x : w) total += (x = rng.uniform(1, 1000));
  const std::uint64_t spare = kProbabilityUnits - k;
  units.resize(k);
  std::uint64_t used = 0;
  for (std::size_t j = 0; j < k; ++j) used += (units[j] = 1 + w[j] * spare / total);
  for (std::size_t j = 0; used < kProbabilityUnits; ++j, ++used) ++units[j];
}

// The target's (reward, row) of the next (s, a), from the target's engine.
std::uint64_t draw_sparse_target(Rng& rng, std::size_t states, std::size_t k, SparseRow& row) {
  const std::uint64_t reward = rng.uniform(0, kRewardUnits);
  row.next.clear();
  for (std::size_t j = states - k; j < states; ++j) {  // Floyd: k distinct of [0, states)
    const std::size_t t = static_cast<std::size_t>(rng.uniform(0, j));
    row.next.push_back(std::find(row.next.begin(), row.next.end(), t) == row.next.end() ? t : j);
  }
  std::sort(row.next.begin(), row.next.end());
  sparse_weights_to_units(rng, k, row.units);
  return reward;
}

class SparseWriter {
 public:
  SparseWriter(std::ostream& out, const RandomPairSpec& spec) : out_(out), spec_(spec), d_(short_distance(spec.distance)) {}

  void write() {
    out_ << "{\"format\": \"ttql-mdp-pair/1\", \"name\": \"" << spec_.name << "\",\n \"source\": ";
    const bool all = spec_.differ == "all";
    mdp(spec_.differ == "gamma" || all ? Rational(spec_.gamma - spec_.distance) : spec_.gamma, true);
    out_ << ",\n \"target\": ";
    mdp(spec_.gamma, false);
    out_ << "}\n";
  }

 private:
  std::ostream& out_;
  const RandomPairSpec& spec_;
  const ShortDistance d_;
  std::string text_;

  void flush() {
    out_ << text_;
    text_.clear();
  }

  // Rewards and rows of one MDP: two passes over the draws, each from fresh engines.
  void mdp(const Rational& gamma, bool source) {
    const bool all = spec_.differ == "all";
    const bool move_r = source && (spec_.differ == "r" || all), move_p = source && (spec_.differ == "P" || all);
    const std::size_t S = spec_.states, A = spec_.actions, K = spec_.successors;
    out_ << "{\"gamma\": \"" << (is_decimal(gamma) ? to_decimal_string(gamma) : to_rational_string(gamma)) << "\",\n  \"reward\": [";
    Rng target(spec_.seed), perturb(spec_.seed ^ 0x9e3779b97f4a7c15ULL);
    SparseRow row;
    std::vector<std::uint64_t> q;
    for (std::size_t s = 0; s < S; ++s) {
      text_ += s ? ",\n   [" : "\n   [";
      for (std::size_t a = 0; a < A; ++a) {
        const std::uint64_t r = draw_sparse_target(target, S, K, row);
        if (a) text_ += ',';
        if (move_r) reward_moved(r, perturb.uniform(0, 1) != 0);
        else append_decimal(text_, r, 3);
        if (move_p) sparse_weights_to_units(perturb, K, q);  // keeps the engines in step per (s, a)
      }
      text_ += ']';
      if (text_.size() > (1 << 20)) flush();
    }
    text_ += "],\n  \"transition\": [";
    target = Rng(spec_.seed);
    perturb = Rng(spec_.seed ^ 0x9e3779b97f4a7c15ULL);
    for (std::size_t s = 0; s < S; ++s) {
      text_ += s ? ",\n   [" : "\n   [";
      for (std::size_t a = 0; a < A; ++a) {
        draw_sparse_target(target, S, K, row);
        if (move_r) perturb.uniform(0, 1);
        if (move_p) sparse_weights_to_units(perturb, K, q);
        text_ += a ? ",\n    {" : "\n    {";
        for (std::size_t j = 0; j < K; ++j) {
          text_ += j ? ", \"" : "\"";
          text_ += std::to_string(row.next[j]);
          text_ += "\": ";
          if (move_p) probability_mixed(row.units[j], q[j]);
          else append_decimal(text_, row.units[j], 4);
        }
        text_ += '}';
      }
      text_ += ']';
      if (text_.size() > (1 << 20)) flush();
    }
    text_ += "]}";
    flush();
  }

  // clamp(r +- d, 0, 1) for r = units / 1000.
  void reward_moved(std::uint64_t units, bool up) {
    if (d_.usable) {
      const std::int64_t scale = static_cast<std::int64_t>(d_.scale) * 1000;
      std::int64_t x = static_cast<std::int64_t>(units * d_.scale) + (up ? 1 : -1) * static_cast<std::int64_t>(d_.numerator * 1000);
      x = std::clamp<std::int64_t>(x, 0, scale);
      append_decimal(text_, static_cast<std::uint64_t>(x), 3 + d_.places);
      return;
    }
    Rational r(static_cast<unsigned long>(units), kRewardUnits);
    r += up ? spec_.distance : Rational(-spec_.distance);
    if (r < 0) r = 0;
    if (r > 1) r = 1;
    text_ += number_text(r);
  }

  // (1 - d) p + d q for p, q in units of 10^-4: exact, so the row still sums to 1.
  void probability_mixed(std::uint64_t p, std::uint64_t q) {
    if (d_.usable) {
      append_decimal(text_, (d_.scale - d_.numerator) * p + d_.numerator * q, 4 + d_.places);
      return;
    }
    const Rational x = (1 - spec_.distance) * Rational(static_cast<unsigned long>(p), kProbabilityUnits) +
                        spec_.distance * Rational(static_cast<unsigned long>(q), kProbabilityUnits);
    text_ += number_text(x);
  }
};

}  // namespace

void write_sparse_pair(std::ostream& out, const RandomPairSpec& spec) { SparseWriter(out, spec).write(); }

}  // namespace ttql::random_parts
