// The DOM reader of ttql-mdp-pair/1: the strict JSON tree (core/json_reader) walked rule by
// rule. It is the oracle of the streaming reader that ttql-certify uses (src/mdp/pair_reader):
// tests and bench-input compare the two, fault for fault; nothing in src/ calls it.
#pragma once
#include "ttql/core/json_reader.hpp"
#include "ttql/mdp/mdp.hpp"

namespace ttql {

// Reads a `ttql-mdp-pair/1` document (docs/input-format.md). Throws InputError naming the
// JSON pointer and the reason for: unknown, missing or duplicate keys, wrong shapes or
// kinds, indices out of range, non-rational or non-finite numbers, negative
// probabilities, rows whose exact sum is not 1 (without `normalize`), gamma outside [0,1),
// a state without choices, and state or per-state choice counts that differ between source
// and target. A ragged pair is padded with copies of each short state's last choice.
MdpPair parse_mdp_pair(const JsonValue& document, const ParseOptions& options);

}  // namespace ttql
