#include "ttql/mdp/prism_import.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "ttql/core/input_error.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/mdp/pair_document.hpp"
#include "ttql/mdp/pair_reader.hpp"

namespace ttql {
namespace {

// One significant line of a PRISM file: its number (from 1) and its whitespace-separated fields.
struct Line {
  std::size_t number;
  std::vector<std::string> fields;
};

// A file's lines, without blank lines and '#' comments (PRISM's headers such as
// "# Transitions (MDP)" or "# Reward structure "r"" are comments too).
class PrismFile {
 public:
  PrismFile(std::string path, std::size_t max_bytes) : path_(std::move(path)) {
    std::string text;
    try {
      text = read_file_limited(path_, max_bytes);
    } catch (const InputError& e) {
      throw InputError::at(path_, e.reason);
    }
    std::size_t number = 0;
    std::istringstream in(text);
    for (std::string raw; std::getline(in, raw);) {
      ++number;
      std::istringstream words(raw);
      Line line{number, {}};
      for (std::string w; words >> w;) line.fields.push_back(std::move(w));
      if (!line.fields.empty() && line.fields[0][0] != '#') lines_.push_back(std::move(line));
    }
  }
  const std::vector<Line>& lines() const { return lines_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(std::size_t line, const std::string& reason) const {
    throw InputError::at(path_ + ":" + std::to_string(line), reason);
  }
  [[noreturn]] void fail(const std::string& reason) const { throw InputError::at(path_, reason); }

  // A non-negative integer field below `limit`; `what` names it in the message.
  std::size_t index(const Line& line, std::size_t i, std::size_t limit, const char* what) const {
    const std::string& f = line.fields[i];
    if (f.empty() || f.size() > 18 || !std::all_of(f.begin(), f.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      fail(line.number, std::string(what) + " " + quote_text(f, '\'', 40) + " is not a non-negative integer");
    const std::size_t v = std::stoull(f);
    if (v >= limit) fail(line.number, std::string(what) + " " + f + " is out of range [0, " + std::to_string(limit) + ")");
    return v;
  }

  // An exact rational field, in PRISM's (Java's) spelling: ".5" and "5." are decimals too.
  Rational number(const Line& line, std::size_t i, const char* what) const {
    std::string text = line.fields[i];
    auto digit = [&](std::size_t j) { return j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])); };
    const std::size_t sign = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
    if (text.size() > sign && text[sign] == '.' && digit(sign + 1)) text.insert(sign, "0");
    if (auto dot = text.find('.'); dot != std::string::npos && dot > sign && digit(dot - 1) && !digit(dot + 1))
      text.insert(dot + 1, "0");
    std::string why;
    auto q = parse_rational(text, why);
    if (!q) fail(line.number, std::string(what) + " " + quote_text(line.fields[i], '\'', 60) + " is not an exact rational: " + why);
    return *q;
  }

 private:
  std::string path_;
  std::vector<Line> lines_;
};

// The header: the first significant line, `count` non-negative integers.
std::vector<std::size_t> header(const PrismFile& f, std::size_t count, const char* form) {
  if (f.lines().empty()) f.fail("the file has no header line \"" + std::string(form) + "\"");
  const Line& h = f.lines().front();
  if (h.fields.size() != count)
    f.fail(h.number, "the header must be \"" + std::string(form) + "\" (" + std::to_string(count) + " numbers), found " +
                         std::to_string(h.fields.size()) + " fields" +
                         (count == 3 && h.fields.size() == 2 ? " (a Markov chain's header; this reads MDPs)" : ""));
  std::vector<std::size_t> v;
  for (std::size_t i = 0; i < count; ++i) v.push_back(f.index(h, i, std::size_t{1} << 60, "header field"));
  return v;
}

void check_count(const PrismFile& f, std::size_t declared, std::size_t found, const char* what) {
  if (declared != found)
    f.fail(f.lines().front().number, "the header declares " + std::to_string(declared) + " " + what + ", the file has " +
                                         std::to_string(found));
}

struct Choice {
  std::size_t line;  // first line of this choice
  std::string label;
  std::map<std::size_t, Rational> row;
};

struct PrismMdp {
  Mdp mdp;
  std::vector<Choice> choices;  // index s * actions + a, rows moved out into mdp
  std::string tra;
};

// Transitions: (s, k) -> choice, with every per-line and count rule of the .tra file.
std::map<std::pair<std::size_t, std::size_t>, Choice> read_transitions(const PrismFile& f, std::size_t& states,
                                                                        std::size_t& choices_declared) {
  const auto h = header(f, 3, "states choices transitions");
  states = h[0];
  choices_declared = h[1];
  if (states == 0) f.fail(f.lines().front().number, "an MDP needs at least one state");
  std::map<std::pair<std::size_t, std::size_t>, Choice> choices;
  std::size_t transitions = 0;
  for (std::size_t i = 1; i < f.lines().size(); ++i) {
    const Line& line = f.lines()[i];
    if (line.fields[0] == "-") continue;  // an initial state: irrelevant to Q*
    if (line.fields.size() != 4 && line.fields.size() != 5)
      f.fail(line.number, "a transition line is \"s choice s' p [action]\", found " + std::to_string(line.fields.size()) +
                              " fields");
    const std::size_t s = f.index(line, 0, states, "state");
    const std::size_t k = f.index(line, 1, std::max<std::size_t>(choices_declared, 1), "choice");
    const std::size_t next = f.index(line, 2, states, "state");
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
  check_count(f, h[2], transitions, "transitions");
  check_count(f, choices_declared, choices.size(), "choices");
  return choices;
}

// r(s) from a .srew file; absent states have reward 0.
std::vector<Rational> read_state_rewards(const PrismFile& srew, std::size_t states, const std::string& tra_path) {
  const auto h = header(srew, 2, "states nonzeros");
  if (h[0] != states)
    srew.fail(srew.lines().front().number, "the header declares " + std::to_string(h[0]) + " states, but " + excerpt(tra_path) +
                                               " has " + std::to_string(states));
  std::vector<Rational> reward(states, 0);
  std::vector<std::size_t> reward_line(states, 0);
  for (std::size_t i = 1; i < srew.lines().size(); ++i) {
    const Line& line = srew.lines()[i];
    if (line.fields.size() != 2) srew.fail(line.number, "a state reward line is \"s r\", found " + std::to_string(line.fields.size()) + " fields");
    const std::size_t s = srew.index(line, 0, states, "state");
    if (reward_line[s])
      srew.fail(line.number, "state " + std::to_string(s) + " already has a reward on line " + std::to_string(reward_line[s]));
    reward_line[s] = line.number;
    reward[s] = srew.number(line, 1, "reward");
  }
  check_count(srew, h[1], srew.lines().size() - 1, "rewards");
  return reward;
}

PrismMdp read_prism(const PrismFiles& files, const Rational& gamma, const PrismImportOptions& options) {
  if (gamma < 0 || gamma >= 1) throw std::invalid_argument("gamma must be in [0, 1)");
  const PrismFile tra(files.transitions, options.max_bytes);
  std::size_t states = 0, declared = 0;
  PrismMdp out;
  out.tra = tra.path();
  auto choices = read_transitions(tra, states, declared);
  // A state without choices (found before anything of size `states` is allocated).
  std::size_t next_state = 0;
  for (const auto& entry : choices) {
    if (entry.first.first > next_state) break;
    next_state = entry.first.first + 1;
  }
  if (next_state < states)
    tra.fail(tra.lines().front().number, "state " + std::to_string(next_state) +
                                             " has no transitions (a deadlock); give it a choice, e.g. a self-loop");

  // The same number of choices in every state, numbered 0..A-1.
  std::vector<std::size_t> count(states, 0);
  std::vector<std::size_t> first_line(states, 0);
  for (const auto& [key, c] : choices) {
    const auto [s, k] = key;
    if (k != count[s])
      tra.fail(c.line, "state " + std::to_string(s) + " has choice " + std::to_string(k) + " but no choice " +
                           std::to_string(count[s]));
    ++count[s];
    if (!first_line[s]) first_line[s] = c.line;
  }
  const std::size_t actions = *std::max_element(count.begin(), count.end());
  for (std::size_t s = 0; s < states; ++s) {
    if (count[s] != actions)
      tra.fail(first_line[s], "state " + std::to_string(s) + " has " + std::to_string(count[s]) + " choice(s) but others have " +
                                  std::to_string(actions) + "; the pair format needs the same actions in every state");
  }

  // Rows sum to exactly 1 (or are rescaled by their exact sum).
  Mdp& m = out.mdp;
  m.states = states;
  m.actions = actions;
  m.gamma = gamma;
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
    std::vector<Transition> row;
    for (const auto& [next, p] : c.row)
      if (p != 0) row.push_back(Transition{next, sum == 1 ? p : Rational(p / sum)});
    m.rows.push_back(std::move(row));  // std::map order is (s, k): index s * actions + k
    c.row.clear();
    out.choices.push_back(std::move(c));
  }

  // State rewards: r(s) for every action of s.
  const std::vector<Rational> reward = read_state_rewards(PrismFile(files.state_rewards, options.max_bytes), states, tra.path());
  for (std::size_t s = 0; s < states; ++s)
    for (std::size_t a = 0; a < actions; ++a) m.reward.push_back(reward[s]);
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
  if (s.mdp.states != t.mdp.states || s.mdp.actions != t.mdp.actions)
    throw InputError::at(t.tra, "has " + std::to_string(t.mdp.states) + " states x " + std::to_string(t.mdp.actions) +
                                " actions, but " + excerpt(s.tra) + " has " + std::to_string(s.mdp.states) + " x " +
                                std::to_string(s.mdp.actions) + "; a pair shares its states and actions");
  for (std::size_t i = 0; i < s.choices.size(); ++i) {
    const Choice &a = s.choices[i], &b = t.choices[i];
    if (!a.label.empty() && !b.label.empty() && a.label != b.label)
      throw InputError::at(t.tra + ":" + std::to_string(b.line),
                       "state " + std::to_string(i / s.mdp.actions) + " choice " + std::to_string(i % s.mdp.actions) +
                           " is labelled " + quote_text(b.label, '\'') + " here but " + quote_text(a.label, '\'') + " in " + excerpt(s.tra) + ":" +
                           std::to_string(a.line) + "; choices are paired by index, so list them in the same order");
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
