// The rules of a pair file, checked on the raw reading in the order of the DOM reader
// (parse_mdp_pair, tests/oracle/), the streaming reader's oracle.
#include <algorithm>
#include <cctype>

#include "raw_pair.hpp"
#include "ttql/core/names.hpp"

namespace ttql::raw {
namespace {


std::string array_size_reason(std::size_t expected, const char* what, std::size_t found) {
  return "expected " + std::to_string(expected) + " " + what + ", found " + std::to_string(found);
}

void require(Kind kind, Kind expected, const std::string& ptr) {
  if (kind != expected) throw InputError(ptr, std::string("expected ") + kind_name(expected) + ", found " + kind_name(kind));
}

void require_size(std::size_t found, std::size_t expected, const std::string& ptr, const char* what) {
  if (found != expected) throw InputError(ptr, array_size_reason(expected, what, found));
}

void check_mdp_keys(const RawMdp& m, const std::string& ptr) {
  require(m.kind, Kind::object, ptr);
  if (m.unknown_key) raise(*m.unknown_key);
  const std::pair<bool, const char*> keys[] = {{m.has_gamma, "gamma"}, {m.has_reward, "reward"}, {m.has_transition, "transition"}};
  for (const auto& [present, name] : keys)
    if (!present) throw InputError(pointer_append(ptr, name), std::string("missing required key \"") + name + "\"");
}

Rational exact_sum(const std::vector<Transition>& row) {
  Rational sum = 0;
  for (const auto& t : row) sum += t.probability.value();
  return sum;
}

// The row's remaining rules once S is known, then its final form: sorted, no zeros.
void finish_row(std::vector<Transition>& row, const RowShape& shape, const PlacedFault* fault, const std::string& ptr,
                std::size_t states, const ParseOptions& options, NormalizationRecord& record) {
  if (shape.form == RowForm::dense) {
    require_size(shape.length, states, ptr, "probabilities (one per next state)");
  } else if (shape.form == RowForm::sparse) {
    // Entries up to the first fault are all kept, in member order.
    for (const auto& t : row)
      if (t.next >= states)
        throw InputError(pointer_append(ptr, std::to_string(t.next)), "state index " + std::to_string(t.next) +
                                                                          " is out of range [0, " + std::to_string(states) + ")");
  }
  if (fault) raise(fault->fault);
  if (shape.form == RowForm::sparse) {
    std::erase_if(row, [](const Transition& t) { return sign(t.probability) == 0; });
    if (!std::is_sorted(row.begin(), row.end(), [](const Transition& x, const Transition& y) { return x.next < y.next; }))
      std::sort(row.begin(), row.end(), [](const Transition& x, const Transition& y) { return x.next < y.next; });
  }
  if (shape.sums_to_one) return;
  const Rational sum = exact_sum(row);
  if (!options.normalize) throw InputError(ptr, "probabilities sum to " + rational_excerpt(sum) + ", not exactly 1 (see --normalize)");
  check_normalizable(sum, options.normalize_tolerance, ptr, record);
  if (sum != 1)
    for (auto& t : row) t.probability = t.probability.value() / sum;
}

const PlacedFault* fault_at(const std::map<std::size_t, PlacedFault>& faults, std::size_t key) {
  if (faults.empty()) return nullptr;
  auto it = faults.find(key);
  return it == faults.end() ? nullptr : &it->second;
}

// State s's choice count k(s), the size of its reward row: at least 1 in the source, and the
// source's in the target (a pair shares its choice sets). `source` is null for the source.
std::uint32_t choice_count(const RawMdp& raw, std::size_t s, const std::string& r_ptr, const std::vector<std::uint32_t>* source) {
  const std::size_t k = raw.reward_row_size[s];
  if (!source && k == 0) throw InputError(pointer_append(r_ptr, s), no_choice_reason(s));
  if (source && k != (*source)[s]) throw InputError(pointer_append(r_ptr, s), choice_mismatch_reason(s, k, (*source)[s]));
  return static_cast<std::uint32_t>(k);
}

Mdp build_mdp(RawMdp& raw, const std::string& ptr, std::size_t states, std::size_t actions, const std::vector<std::uint32_t>* source,
              std::vector<std::uint32_t>& counts, const ParseOptions& options, NormalizationRecord& record) {
  check_mdp_keys(raw, ptr);
  Mdp m;
  m.states = states;
  m.actions = actions;
  const std::string g_ptr = pointer_append(ptr, "gamma");
  if (raw.gamma_fault) raise(*raw.gamma_fault);
  m.gamma = raw.gamma;
  if (m.gamma < 0 || m.gamma >= 1) throw InputError(g_ptr, "gamma = " + to_rational_string(m.gamma) + " is outside [0, 1)");
  const std::string r_ptr = pointer_append(ptr, "reward"), t_ptr = pointer_append(ptr, "transition");
  require(raw.reward_kind, Kind::array, r_ptr);
  require_size(raw.reward_row_kind.size(), states, r_ptr, "reward rows (one per state)");
  require(raw.transition_kind, Kind::array, t_ptr);
  require_size(raw.block_kind.size(), states, t_ptr, "transition blocks (one per state)");
  // State s's rewards and rows start at `first`: every earlier state had k(s) of each.
  counts.assign(states, 0);
  for (std::size_t s = 0, first = 0; s < states; first += counts[s++]) {
    require(raw.reward_row_kind[s], Kind::array, pointer_append(r_ptr, s));
    const std::uint32_t k = counts[s] = choice_count(raw, s, r_ptr, source);
    require(raw.block_kind[s], Kind::array, pointer_append(t_ptr, s));
    require_size(raw.block_size[s], k, pointer_append(t_ptr, s), "transition rows (one per reward of the state)");
    const PlacedFault* reward_fault = fault_at(raw.reward_faults, s);
    for (std::size_t a = 0; a < k; ++a) {
      if (reward_fault && reward_fault->at == a) raise(reward_fault->fault);
      const std::size_t i = first + a;
      const RowShape& shape = raw.shapes[i];
      if (shape.sums_to_one && shape.form == RowForm::dense && shape.length == states) continue;  // the common case: nothing left
      finish_row(raw.rows[i], shape, fault_at(raw.row_faults, i), pointer_append(pointer_append(t_ptr, s), a), states, options, record);
    }
  }
  set_choices(m, std::move(raw.rewards), std::move(raw.rows), counts);
  return m;
}

}  // namespace

MdpPair checked_pair(RawPair& raw, const ParseOptions& options) {
  require(raw.root_kind, Kind::object, "");
  if (raw.unknown_key) raise(*raw.unknown_key);
  if (!raw.source.present) throw InputError("/source", "missing required key \"source\"");
  if (!raw.target.present) throw InputError("/target", "missing required key \"target\"");
  if (raw.has_format) {
    require(raw.format_kind, Kind::string, "/format");
    if (raw.format != "ttql-mdp-pair/1")
      throw InputError("/format", "unsupported format " + quote_text(raw.format) + " (this tool reads ttql-mdp-pair/1)");
  }
  MdpPair pair;
  pair.normalized = options.normalize;
  if (options.normalize) pair.normalization.tolerance = options.normalize_tolerance;
  pair.name = options.default_name;
  if (raw.has_name) {
    require(raw.name_kind, Kind::string, "/name");
    pair.name = raw.name;
  }
  if (!valid_pair_name(pair.name))
    throw InputError(raw.has_name ? "/name" : "",
                     "name " + quote_text(pair.name) + " " + kPairNameRule);
  // S and A come from /source/reward.
  check_mdp_keys(raw.source, "/source");
  require(raw.source.reward_kind, Kind::array, "/source/reward");
  if (raw.source.reward_row_kind.empty()) throw InputError("/source/reward", "an MDP needs at least one state");
  require(raw.source.reward_row_kind[0], Kind::array, "/source/reward/0");
  // A is the most choices of a state (the longest source reward row); a row that is no array
  // counts 0 and is refused in its turn.
  const std::size_t states = raw.source.reward_row_kind.size();
  const std::size_t actions = *std::max_element(raw.source.reward_row_size.begin(), raw.source.reward_row_size.end());
  std::vector<std::uint32_t> counts, target_counts;
  pair.source = build_mdp(raw.source, "/source", states, actions, nullptr, counts, options, pair.normalization);
  pair.target = build_mdp(raw.target, "/target", states, actions, &counts, target_counts, options, pair.normalization);
  share_equal_components(pair);
  return pair;
}

}  // namespace ttql::raw
