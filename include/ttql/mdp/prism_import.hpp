// PRISM's and Storm's explicit MDP files (a .tra transition file, state rewards, transition
// rewards) read exactly, and written as a ttql-mdp-pair/1 document (docs/input-format.md,
// "Importing from numpy, PRISM and Storm").
#pragma once
#include "ttql/core/rational.hpp"

#include <cstddef>
#include <string>

#include "ttql/mdp/input_file.hpp"
#include "ttql/mdp/mdp.hpp"

namespace ttql {

struct PrismFiles {
  // .tra: PRISM's header "states choices transitions" or Storm's "mdp" (or neither), then
  // lines "s choice s' p [action]"
  std::string transitions;
  // PRISM's .srew ("states nonzeros", then "s r") or Storm's .state.rew ("s r" only); empty:
  // every state reward 0
  std::string state_rewards;
  // PRISM's .trew ("states choices transitions", then "s choice s' r") or Storm's .trans.rew
  // ("s choice s' r", an optional "mdp" first); empty: none
  std::string transition_rewards;
};

struct PrismImportOptions {
  bool normalize = false;                  // divide each row by its exact sum instead of rejecting it
  Rational normalize_tolerance = kDefaultNormalizeTolerance;  // with normalize: |sum - 1| beyond it is refused
  std::size_t max_bytes = kDefaultMaxInputMiB << 20;  // larger files are refused before reading
  std::string name;                        // the document's "name"; empty: none (the file's stem is used)
};

// Reads one MDP from PRISM's or Storm's explicit format, every number an exact rational read
// from its text (".5" and "5." as Java writes them, "1/3" as exact PRISM writes it). Choice k
// of state s becomes action k, with r(s, k) = r(s) + sum_s' P(s' | s, k) R(s, k, s') from the
// state rewards r and transition rewards R. States may have different numbers of choices
// k(s): A is the largest, and the Mdp is ragged (choice a >= k(s) an exact copy of choice
// k(s) - 1, Mdp::choices). Blank lines and lines starting with '#' are
// skipped, and so are initial-state lines ("- ..."). A reward file's format is told by its
// name (.srew, .trew: PRISM; .state.rew, .trans.rew: Storm), else by a PRISM header naming the
// model's state count, else it is the .tra's. Without PRISM's header the states are 0 .. the
// largest index in the .tra. Throws InputError whose pointer is "FILE:LINE" (or "FILE" for an
// unreadable file) on: a missing, unreadable or too large file; a DRN file; a Storm format
// hint other than "mdp"; a PRISM header that is not "states choices transitions" (resp.
// "states nonzeros") in non-negative integers; a line of the wrong length; a state
// index out of range; a choice index beyond the header's choice count, or a gap in a state's
// choices; a transition given twice; differing action labels within a choice; a number that
// is not an exact rational, a negative probability; counts that differ from the header;
// a reward file's state or choice count different from the .tra's; a transition reward for
// a transition the .tra does not have, or given twice; a state with no choices (the message
// offers a self-loop); and a row whose exact sum is not 1 (with `normalize`: a row summing to 0, or one further from 1
// than normalize_tolerance).
// Precondition: 0 <= gamma < 1 (checked: std::invalid_argument otherwise).
Mdp read_prism_mdp(const PrismFiles& files, const Rational& gamma, const PrismImportOptions& options);

// The ttql-mdp-pair/1 document of the pair (source, target) read by read_prism_mdp, with
// sparse rows and every number exact (decimal text where it has one, else "P/Q"), ragged where
// the models are (k(s) choices listed for state s). Also throws InputError if the two MDPs
// differ in state count or in a state's choice count (naming the first such state), if a choice carries
// different action labels in the two files (choices are paired by index), or if
// options.name is not a valid pair name (pointer "--name"). The document is parsed back and
// compared with what was read before it is returned; a difference throws std::logic_error.
std::string import_prism_pair(const PrismFiles& source, const PrismFiles& target, const Rational& gamma_source,
                              const Rational& gamma_target, const PrismImportOptions& options);

}  // namespace ttql
