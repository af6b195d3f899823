#include "ttql/sim/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "ttql/core/rounding.hpp"

namespace ttql {
namespace {
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

Rng::Rng(std::uint64_t seed) {
  for (auto& s : s_) s = splitmix64(seed);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

std::uint64_t run_seed(std::uint64_t base, std::uint64_t run) {
  std::uint64_t x = base + run;
  return splitmix64(x);
}

SimModel make_sim_model(const Mdp& m) {
  SimModel sim;
  sim.states = m.states;
  sim.actions = m.actions;
  sim.gamma = to_double_nearest(m.gamma);
  sim.choice_counts.assign(m.choice_counts.begin(), m.choice_counts.end());
  for (const auto& r : m.reward) sim.reward.push_back(to_double_nearest(r));
  sim.start.push_back(0);
  for (const auto& row : m.rows) {
    const std::size_t k = row.size(), b = sim.next.size();
    std::vector<double> scaled(k);
    for (std::size_t j = 0; j < k; ++j) {
      sim.next.push_back(static_cast<std::uint32_t>(row[j].next));
      sim.prob.push_back(to_double_nearest(row[j].probability));
      scaled[j] = sim.prob.back() * static_cast<double>(k);
    }
    // Vose's alias method: columns below 1 are topped up from columns above 1.
    sim.alias_prob.resize(b + k, 1.0);
    sim.alias_next.resize(b + k);
    for (std::size_t j = 0; j < k; ++j) sim.alias_next[b + j] = sim.next[b + j];
    std::vector<std::size_t> small, large;
    for (std::size_t j = 0; j < k; ++j) (scaled[j] < 1.0 ? small : large).push_back(j);
    while (!small.empty() && !large.empty()) {
      const std::size_t l = small.back(), g = large.back();
      small.pop_back();
      sim.alias_prob[b + l] = scaled[l];
      sim.alias_next[b + l] = sim.next[b + g];
      scaled[g] = (scaled[g] + scaled[l]) - 1.0;
      if (scaled[g] < 1.0) {
        large.pop_back();
        small.push_back(g);
      }
    }
    // Columns left over are 1 up to rounding: keep them whole.
    for (std::size_t j : small) sim.alias_prob[b + j] = 1.0;
    for (std::size_t j : large) sim.alias_prob[b + j] = 1.0;
    sim.start.push_back(sim.next.size());
  }
  return sim;
}

void state_values(const SimModel& m, const std::vector<double>& q, std::vector<double>& v) {
  v.resize(m.states);
  for (std::size_t s = 0; s < m.states; ++s)
    v[s] = *std::max_element(q.begin() + static_cast<std::ptrdiff_t>(s * m.actions),
                             q.begin() + static_cast<std::ptrdiff_t>(s * m.actions + m.choices(s)));
}

double mnbe(const SimModel& m, const std::vector<double>& q) {
  std::vector<double> v;
  state_values(m, q, v);
  double worst = 0;
  m.each_real([&](std::size_t sa) {
    double e = 0;
    for (std::size_t k = m.start[sa]; k < m.start[sa + 1]; ++k) e += m.prob[k] * v[m.next[k]];
    worst = std::max(worst, std::fabs(q[sa] - (m.reward[sa] + m.gamma * e)));
  });
  return worst;
}

}  // namespace ttql
