// Writing a pair back as a ttql-mdp-pair/1 document (docs/input-format.md).
#pragma once
#include <ostream>
#include <string>

#include "ttql/mdp/mdp.hpp"

namespace ttql {

// One MDP as the document's "source" or "target" object: every number exact (a JSON
// decimal when its denominator is 2^a 5^b, else a "P/Q" string), every row sparse
// ({"s'": p, ...} in the row's order), which reading it back gives again. A ragged model
// (m.ragged()) is written with its real choices only, k(s) per state, not its aliases.
void write_mdp_object(std::ostream& out, const Mdp& m);

// The whole document of `pair`, its name included (escaped to printable ASCII, so that the
// JSON stays well-formed even for a name the reader will then refuse).
std::string pair_document(const MdpPair& pair);

}  // namespace ttql
