// Reading a ttql-mdp-pair/1 document at disk speed: one pass over the text, no DOM, each
// number's decimal text read straight into an exact rational (issue 14).
#pragma once
#include <string_view>

#include "ttql/mdp/mdp.hpp"

namespace ttql {

// Reads the document `text` (docs/input-format.md). Throws InputError naming the JSON
// pointer and the reason for: unknown, missing or duplicate keys, wrong shapes or kinds,
// indices out of range, non-rational or non-finite numbers, negative probabilities, rows
// whose exact sum is not 1 (without `normalize`), gamma outside [0,1), a state without
// choices (an empty reward row), and state or per-state choice counts that differ between
// source and target. State s's k(s) choices are the length of its source reward row, A the
// largest k(s); a ragged pair is padded (Mdp::choices, set_choices). The same pair, and for bad input the same
// InputError, as the tests' DOM oracle parse_mdp_pair(read_json_strict(text), options)
// (tests/oracle/dom_pair_reader.hpp), with two differences: the reason given for malformed JSON is worded by this
// reader (it starts with "malformed JSON" too, and names the same pointer), and a JSON
// number beyond double range (1e400) is read exactly from its text, not refused.
// Memory: the pair itself plus O(1) per transition row; the text is not copied.
MdpPair read_mdp_pair(std::string_view text, const ParseOptions& options);

}  // namespace ttql
