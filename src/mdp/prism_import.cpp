#include "ttql/mdp/prism_import.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "ttql/core/excerpt.hpp"
#include "ttql/core/input_error.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/mdp/pair_document.hpp"
#include "ttql/mdp/pair_reader.hpp"

#include "explicit_file.hpp"
#include "explicit_rewards.hpp"

namespace ttql {
namespace {

struct Choice {
  std::size_t line;  // first line of this choice
  std::string label;
  std::map<std::size_t, Rational> row;
};

struct PrismMdp {
  Mdp mdp;
  std::vector<Choice> choices;  // state by state, choice by choice (real choices only), rows moved out into mdp
  std::vector<std::size_t> first_choice;  // state s's choices are choices[first_choice[s] .. first_choice[s + 1])
  std::string tra;
};

// The first line of a .tra: PRISM's header "states choices transitions" (then the counts are
// checked), Storm's format hint "mdp", or already a transition (Storm writes no header).
struct TraHead {
  ExplicitFormat format = ExplicitFormat::storm;
  std::size_t first_data = 0;
  std::vector<std::size_t> counts;  // PRISM's header
};

TraHead tra_head(const ExplicitFile& f) {
  if (f.lines().empty())
    f.fail("the file has no header line \"states choices transitions\" (PRISM) and no transitions (Storm)");
  const ExplicitLine& first = f.lines().front();
  TraHead head;
  if (is_format_hint(first)) {
    const std::string& hint = first.fields[0];
    if (hint != "mdp")
      f.fail(first.number, "Storm's format hint " + quote_text(hint, '\'', 40) + " is not \"mdp\"" +
                               (hint == "dtmc" || hint == "ctmc" ? " (a Markov chain); this reads MDPs" : "; this reads MDPs"));
    head.first_data = 1;
  } else if (first.fields.size() != 4 && first.fields.size() != 5) {
    head.format = ExplicitFormat::prism;
    head.counts = prism_header(f, 3, "states choices transitions");
    head.first_data = 1;
  }
  return head;
}

// Transitions: (s, k) -> choice, with every per-line and count rule of the .tra file. Without
// PRISM's header, the states are 0 .. the largest index named.
std::map<std::pair<std::size_t, std::size_t>, Choice> read_transitions(const ExplicitFile& f, const TraHead& head,
                                                                        std::size_t& states) {
  const bool counted = head.format == ExplicitFormat::prism;
  const std::size_t limit = counted ? head.counts[0] : std::size_t{1} << 60;
  const std::size_t choice_limit = counted ? std::max<std::size_t>(head.counts[1], 1) : std::size_t{1} << 60;
  if (counted && limit == 0) f.fail(f.lines().front().number, "an MDP needs at least one state");
  std::map<std::pair<std::size_t, std::size_t>, Choice> choices;
  std::size_t transitions = 0, largest = 0;
  for (std::size_t i = head.first_data; i < f.lines().size(); ++i) {
    const ExplicitLine& line = f.lines()[i];
    if (line.fields[0] == "-") continue;  // an initial state: irrelevant to Q*
    if (line.fields.size() != 4 && line.fields.size() != 5)
      f.fail(line.number, "a transition line is \"s choice s' p [action]\", found " + std::to_string(line.fields.size()) +
                              " fields");
    const std::size_t s = f.index(line, 0, limit, "state");
    const std::size_t k = f.index(line, 1, choice_limit, "choice");
    const std::size_t next = f.index(line, 2, limit, "state");
    largest = std::max({largest, s, next});
    const Rational p = f.number(line, 3, "probability");
    if (p < 0) f.fail(line.number, "negative probability " + to_rational_string(p));
    const std::string label = line.fields.size() == 5 ? line.fields[4] : "";
    auto [it, fresh] = choices.try_emplace({s, k}, Choice{line.number, label, {}});
    Choice& c = it->second;
    if (c.label != label)
      f.fail(line.number, "state " + std::to_string(s) + " choice " + std::to_string(k) + " is labelled " + quote_text(c.label, '\'') +
                              " on line " + std::to_string(c.line) + " and " + quote_text(label, '\'') + " here");
    if (c.row.count(next))
      f.fail(line.number, "the transition " + std::to_string(s) + " " + std::to_string(k) + " " + std::to_string(next) +
                              " is given twice");
    c.row.emplace(next, p);
    ++transitions;
  }
  if (choices.empty()) f.fail("the file has no transitions");
  states = counted ? head.counts[0] : largest + 1;
  if (counted) {
    check_count(f, head.counts[2], transitions, "transitions");
    check_count(f, head.counts[1], choices.size(), "choices");
  }
  return choices;
}

PrismMdp read_prism(const PrismFiles& files, const Rational& gamma, const PrismImportOptions& options) {
  if (gamma < 0 || gamma >= 1) throw std::invalid_argument("gamma must be in [0, 1)");
  // One file, one role: a .tra read as its own transition rewards would be a model of P^2.
  const std::string* names[] = {&files.transitions, &files.state_rewards, &files.transition_rewards};
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      std::error_code ec;
      if (!names[i]->empty() && !names[j]->empty() && std::filesystem::equivalent(*names[i], *names[j], ec))
        throw InputError::at(*names[j], "is the same file as " + excerpt(*names[i]) + ": each of TRA, SREW, TREW is its own file");
    }
  const ExplicitFile tra(files.transitions, options.max_bytes);
  const TraHead head = tra_head(tra);
  std::size_t states = 0;
  PrismMdp out;
  out.tra = tra.path();
  auto choices = read_transitions(tra, head, states);
  // A state without choices (found before anything of size `states` is allocated).
  std::size_t next_state = 0;
  for (const auto& entry : choices) {
    if (entry.first.first > next_state) break;
    next_state = entry.first.first + 1;
  }
  if (next_state < states)
    tra.fail(tra.lines().front().number, "state " + std::to_string(next_state) +
                                             " has no transitions (a deadlock); give it a choice, e.g. a self-loop");

  // Each state's choices numbered 0..k(s)-1; A is the largest k(s). A state with fewer is
  // padded with exact copies of its last choice (set_choices, docs/input-format.md).
  std::vector<std::uint32_t> count(states, 0);
  for (const auto& [key, c] : choices) {
    const auto [s, k] = key;
    if (k != count[s])
      tra.fail(c.line, "state " + std::to_string(s) + " has choice " + std::to_string(k) + " but no choice " +
                           std::to_string(count[s]));
    ++count[s];
  }
  const std::size_t actions = *std::max_element(count.begin(), count.end());

  // Transition rewards R(s, k, s') of transitions the .tra lists, read before the rows are
  // normalized: r(s, a) adds their expectation under the row as certified.
  std::map<TransitionKey, Rational> transition_rewards;
  if (!files.transition_rewards.empty())
    transition_rewards = read_transition_rewards(
        ExplicitFile(files.transition_rewards, options.max_bytes), states, choices.size(), head.format,
        [&choices](const TransitionKey& k) {
          const auto c = choices.find({std::get<0>(k), std::get<1>(k)});
          return c != choices.end() && c->second.row.count(std::get<2>(k)) > 0;
        });
  const std::vector<Rational> state_reward =
      files.state_rewards.empty()
          ? std::vector<Rational>(states, 0)
          : read_state_rewards(ExplicitFile(files.state_rewards, options.max_bytes), states, tra.path(), head.format);

  // Rows sum to exactly 1 (or are rescaled by their exact sum).
  Mdp& m = out.mdp;
  m.states = states;
  m.actions = actions;
  m.gamma = gamma;
  std::vector<Rational> rewards;
  std::vector<std::vector<Transition>> rows;
  rewards.reserve(choices.size());
  rows.reserve(choices.size());
  for (auto& [key, c] : choices) {
    Rational sum = 0;
    for (const auto& [next, p] : c.row) sum += p;
    const std::string where = "state " + std::to_string(key.first) + " choice " + std::to_string(key.second);
    if (options.normalize ? sum == 0 : sum != 1)
      tra.fail(c.line, where + ": probabilities sum to " + rational_excerpt(sum) +
                           (options.normalize ? ", so the row cannot be normalized" : ", not exactly 1 (see --normalize)"));
    if (options.normalize && abs_q(sum - 1) > options.normalize_tolerance)
      tra.fail(c.line, where + ": probabilities sum to " + rational_excerpt(sum) + ", further from 1 than --normalize rescales (|sum - 1| > " +
                           rational_excerpt(options.normalize_tolerance) + ", --normalize-tolerance): a row this far off is not rounding; fix the file");
    // r(s, a) = r(s) + sum_s' P(s' | s, a) R(s, a, s') (PRISM's and Storm's expected reward)
    Rational reward = state_reward[key.first];
    std::vector<Transition> row;
    for (const auto& [next, p] : c.row) {
      const Rational q = sum == 1 ? p : Rational(p / sum);
      if (const auto r = transition_rewards.find({key.first, key.second, next}); r != transition_rewards.end())
        reward += q * r->second;
      if (p != 0) row.push_back(Transition{next, q});
    }
    rows.push_back(std::move(row));  // std::map order is (s, k): state by state, choice by choice
    rewards.push_back(std::move(reward));
    c.row.clear();
    out.choices.push_back(std::move(c));
  }
  out.first_choice.reserve(states + 1);
  out.first_choice.push_back(0);
  for (std::size_t s = 0; s < states; ++s) out.first_choice.push_back(out.first_choice.back() + count[s]);
  set_choices(m, std::move(rewards), std::move(rows), std::move(count));
  return out;
}

}  // namespace

Mdp read_prism_mdp(const PrismFiles& files, const Rational& gamma, const PrismImportOptions& options) {
  return read_prism(files, gamma, options).mdp;
}

std::string import_prism_pair(const PrismFiles& source, const PrismFiles& target, const Rational& gamma_source,
                              const Rational& gamma_target, const PrismImportOptions& options) {
  const PrismMdp s = read_prism(source, gamma_source, options);
  const PrismMdp t = read_prism(target, gamma_target, options);
  if (s.mdp.states != t.mdp.states)
    throw InputError::at(t.tra, "has " + std::to_string(t.mdp.states) + " states, but " + excerpt(s.tra) + " has " +
                                    std::to_string(s.mdp.states) + "; a pair shares its states and choices");
  for (std::size_t state = 0; state < s.mdp.states; ++state)
    if (s.mdp.choices(state) != t.mdp.choices(state))
      throw InputError::at(t.tra + ":" + std::to_string(t.choices[t.first_choice[state]].line),
                           "state " + std::to_string(state) + " has " + std::to_string(t.mdp.choices(state)) + " choice(s) here but " +
                               std::to_string(s.mdp.choices(state)) + " in " + excerpt(s.tra) + "; a pair shares its choice sets " +
                               "(choice k of a state is one action in both models)");
  for (std::size_t i = 0; i < s.choices.size(); ++i) {
    const Choice &a = s.choices[i], &b = t.choices[i];
    if (!a.label.empty() && !b.label.empty() && a.label != b.label) {
      const std::size_t state = static_cast<std::size_t>(
          std::upper_bound(s.first_choice.begin(), s.first_choice.end(), i) - s.first_choice.begin() - 1);
      throw InputError::at(t.tra + ":" + std::to_string(b.line),
                       "state " + std::to_string(state) + " choice " + std::to_string(i - s.first_choice[state]) +
                           " is labelled " + quote_text(b.label, '\'') + " here but " + quote_text(a.label, '\'') + " in " + excerpt(s.tra) + ":" +
                           std::to_string(a.line) + "; choices are paired by index, so list them in the same order");
    }
  }
  MdpPair pair;
  pair.name = options.name;
  pair.source = s.mdp;
  pair.target = t.mdp;
  const std::string doc = pair_document(pair);

  MdpPair back;
  try {
    back = read_mdp_pair(doc, ParseOptions{false, "imported"});
  } catch (const InputError& e) {
    if (e.pointer == "/name") throw InputError::at("--name", e.reason);
    throw std::logic_error("the written pair does not parse: " + std::string(e.what()));
  }
  if (!(back.source == s.mdp) || !(back.target == t.mdp))
    throw std::logic_error("the written pair reads back as a different pair");
  return doc;
}

}  // namespace ttql
