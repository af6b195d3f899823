// The DOM reader of ttql-mdp-pair/1 (dom_pair_reader.hpp), kept as the streaming reader's oracle.
#include "dom_pair_reader.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "ttql/core/names.hpp"
#include "ttql/core/rational.hpp"

namespace ttql {

namespace {

const JsonValue& array_of_size(const JsonValue& v, const std::string& ptr, std::size_t expected, const char* what) {
  require_kind(v, JsonValue::Kind::array, ptr);
  if (v.items.size() != expected)
    throw InputError(ptr, std::string("expected ") + std::to_string(expected) + " " + what + ", found " +
                              std::to_string(v.items.size()));
  return v;
}

std::size_t parse_state_key(const std::string& key, std::size_t states, const std::string& ptr) {
  bool canonical = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) &&
                   (key == "0" || key[0] != '0') && key.size() <= 18;
  if (!canonical) throw InputError(ptr, "state key " + quote_text(key) + " is not a state index (a decimal integer)");
  std::size_t s = std::stoull(key);
  if (s >= states)
    throw InputError(ptr, "state index " + key + " is out of range [0, " + std::to_string(states) + ")");
  return s;
}

std::vector<Transition> read_row(const JsonValue& v, const std::string& ptr, std::size_t states, const ParseOptions& options,
                                 NormalizationRecord& record) {
  std::map<std::size_t, Rational> entries;
  if (v.kind == JsonValue::Kind::array) {
    array_of_size(v, ptr, states, "probabilities (one per next state)");
    for (std::size_t s = 0; s < states; ++s) {
      std::string p_ptr = pointer_append(ptr, s);
      Rational p = read_rational(v.items[s], p_ptr);
      if (p < 0) throw InputError(p_ptr, "negative probability " + to_rational_string(p));
      if (p != 0) entries[s] = p;
    }
  } else if (v.kind == JsonValue::Kind::object) {
    for (const auto& [k, pv] : v.members) {
      std::string p_ptr = pointer_append(ptr, k);
      std::size_t s = parse_state_key(k, states, p_ptr);
      if (entries.count(s)) throw InputError(p_ptr, "state " + std::to_string(s) + " given twice");
      Rational p = read_rational(pv, p_ptr);
      if (p < 0) throw InputError(p_ptr, "negative probability " + to_rational_string(p));
      if (p != 0) entries[s] = p;
    }
  } else {
    throw InputError(ptr, std::string("a transition row must be an array (dense) or an object (sparse), found ") +
                              kind_name(v.kind));
  }
  Rational sum = 0;
  for (const auto& [s, p] : entries) sum += p;
  if (options.normalize) {
    check_normalizable(sum, options.normalize_tolerance, ptr, record);
  } else if (sum != 1) {
    throw InputError(ptr, "probabilities sum to " + rational_excerpt(sum) + ", not exactly 1 (see --normalize)");
  }
  std::vector<Transition> row;
  row.reserve(entries.size());
  for (auto& [s, p] : entries) row.push_back(Transition{s, sum == 1 ? p : Rational(p / sum)});
  return row;
}

void check_mdp_keys(const JsonValue& v, const std::string& ptr) {
  check_keys(v, ptr, {"gamma", "reward", "transition"}, {"gamma", "reward", "transition"});
}

// counts: null for the source, whose reward rows give each state's choice count k(s) (one at
// least); the target's must be the same. Choices a >= k(s) are copies of choice k(s) - 1.
Mdp read_mdp(const JsonValue& v, const std::string& ptr, std::size_t states, std::size_t actions, const ParseOptions& options,
             NormalizationRecord& record, const std::vector<std::uint32_t>* source_counts, std::vector<std::uint32_t>& counts) {
  check_mdp_keys(v, ptr);
  Mdp m;
  m.states = states;
  m.actions = actions;
  std::string g_ptr = pointer_append(ptr, "gamma");
  m.gamma = read_rational(*v.find("gamma"), g_ptr);
  if (m.gamma < 0 || m.gamma >= 1)
    throw InputError(g_ptr, "gamma = " + to_rational_string(m.gamma) + " is outside [0, 1)");

  std::string r_ptr = pointer_append(ptr, "reward");
  const JsonValue& rewards = array_of_size(*v.find("reward"), r_ptr, states, "reward rows (one per state)");
  std::string t_ptr = pointer_append(ptr, "transition");
  const JsonValue& trans = array_of_size(*v.find("transition"), t_ptr, states, "transition blocks (one per state)");
  std::vector<Rational> reward;
  std::vector<std::vector<Transition>> rows;
  counts.clear();
  for (std::size_t s = 0; s < states; ++s) {
    std::string rs_ptr = pointer_append(r_ptr, s);
    require_kind(rewards.items[s], JsonValue::Kind::array, rs_ptr);
    const std::size_t k = rewards.items[s].items.size();
    if (!source_counts && k == 0) throw InputError(rs_ptr, no_choice_reason(s));
    if (source_counts && k != (*source_counts)[s]) throw InputError(rs_ptr, choice_mismatch_reason(s, k, (*source_counts)[s]));
    counts.push_back(static_cast<std::uint32_t>(k));
    const JsonValue& rrow = rewards.items[s];
    std::string ts_ptr = pointer_append(t_ptr, s);
    const JsonValue& tblock = array_of_size(trans.items[s], ts_ptr, k, "transition rows (one per reward of the state)");
    for (std::size_t a = 0; a < k; ++a) {
      reward.push_back(read_rational(rrow.items[a], pointer_append(rs_ptr, a)));
      rows.push_back(read_row(tblock.items[a], pointer_append(ts_ptr, a), states, options, record));
    }
    for (std::size_t a = k; a < actions; ++a) {
      reward.push_back(reward.back());
      rows.push_back(rows.back());
    }
  }
  m.reward = std::move(reward);
  m.rows = std::move(rows);
  if (std::any_of(counts.begin(), counts.end(), [actions](std::uint32_t k) { return k != actions; })) m.choice_counts = counts;
  return m;
}

// The state and action counts, taken from /source/reward.
std::pair<std::size_t, std::size_t> shape_of(const JsonValue& mdp, const std::string& ptr) {
  check_mdp_keys(mdp, ptr);  // a misspelt key is named as such, not as a missing one
  const JsonValue* r = mdp.find("reward");
  std::string r_ptr = pointer_append(ptr, "reward");
  require_kind(*r, JsonValue::Kind::array, r_ptr);
  if (r->items.empty()) throw InputError(r_ptr, "an MDP needs at least one state");
  require_kind(r->items[0], JsonValue::Kind::array, pointer_append(r_ptr, 0));
  std::size_t actions = 0;  // the most choices of a state
  for (const JsonValue& row : r->items)
    if (row.kind == JsonValue::Kind::array) actions = std::max(actions, row.items.size());
  return {r->items.size(), actions};
}

}  // namespace

MdpPair parse_mdp_pair(const JsonValue& doc, const ParseOptions& options) {
  check_keys(doc, "", {"format", "name", "source", "target"}, {"source", "target"});
  if (const JsonValue* f = doc.find("format")) {
    require_kind(*f, JsonValue::Kind::string, "/format");
    if (f->text != "ttql-mdp-pair/1")
      throw InputError("/format", "unsupported format " + quote_text(f->text) + " (this tool reads ttql-mdp-pair/1)");
  }
  MdpPair pair;
  pair.normalized = options.normalize;
  if (options.normalize) pair.normalization.tolerance = options.normalize_tolerance;
  pair.name = options.default_name;
  if (const JsonValue* n = doc.find("name")) {
    require_kind(*n, JsonValue::Kind::string, "/name");
    pair.name = n->text;
  }
  if (!valid_pair_name(pair.name))
    throw InputError(doc.find("name") ? "/name" : "",
                     "name " + quote_text(pair.name) + " " + kPairNameRule);
  auto [states, actions] = shape_of(*doc.find("source"), "/source");
  std::vector<std::uint32_t> counts, target_counts;
  pair.source = read_mdp(*doc.find("source"), "/source", states, actions, options, pair.normalization, nullptr, counts);
  pair.target = read_mdp(*doc.find("target"), "/target", states, actions, options, pair.normalization, &counts, target_counts);
  share_equal_components(pair);
  return pair;
}

}  // namespace ttql
