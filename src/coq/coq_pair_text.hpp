// How pair.v writes the pair's data and names (coq_pair.cpp). Private to src/coq/.
#pragma once
#include "ttql/core/rational.hpp"

#include <set>
#include <string>
#include <vector>

#include "ttql/mdp/mdp.hpp"
#include "ttql/documents/certificate.hpp"

namespace ttql::coq_text {

inline const std::string kSourceLabel = "P1,r1,g1", kTargetLabel = "P2,r2,g2";

// A certificate's rational text ("3/5") as an exact rational; throws std::logic_error if not one.
Rational rational_at(const Json& j);

// The words of z in Words.v's code, "w0; w1; ..." (most significant first): |z| in base 2^61,
// each limb but the last plus 2^62, the last plus 2^61 when z < 0; 0 <= z < 2^61 is z itself.
std::string words_of(const Integer& z);

// "[: w0; w1; ... :]", the words of zs one after the other (Words.zs_of decodes them).
std::string words_text(const std::vector<Integer>& zs);

// [x0; x1; ...] as integers over their least common denominator d: "wrow d [: ... :]", which
// Words.wrow decodes to "mkrow d [z0; z1; ...]".
std::string row_text(const std::vector<Rational>& xs);

// "wtable d [[: ... :]; ...]": the rows of q over their least common denominator d, in words
// (Words.wtable decodes it to the tableZ {| t_den := d; t_rows := ... |}).
std::string table_text(const std::vector<std::vector<Rational>>& q);

// "Source Target Source": the corner label "P1,r2,g1" as Chain.pair_normsZ_corners's p r g.
std::string sides_of(const std::string& label);

// The definitions of norms_<tag> for the corners a, b (labels): a record of constants shared by
// every pair of corners with the same r, r' and P, P', each computed once (the norms read only
// r and P: Chain.pair_normsZ_corners), preceded by those of its constants not yet in written
// (added to it). proof gets the proof of pair_normsZ A B = norms_<tag>.
std::string norms_text(const std::string& tag, const std::string& a, const std::string& b,
                       std::set<std::string>& written, std::string& proof);

// Row (s, a) of m's transitions with every successor listed (zeros included).
std::vector<Rational> dense_row(const Mdp& m, std::size_t s, std::size_t a);

// Whether x and y have the same transition rows, exactly.
bool same_transitions(const Mdp& x, const Mdp& y);

// "P1,r2,g1" -> "P1_r2_g1" (a name), "(C Source Target Source)" (the corner's data); the source
// and target corners are D1 and D2.
std::string tag_of(std::string label);

std::string term_of(const std::string& label);

// "prop1-g1-g1-r1-r1-induced.json" -> a Coq identifier for the theorem of that certificate.
std::string theorem_name(const std::string& json_file);

// "source" -> "Source", "target" -> "Target"; "induced" -> "Induced", else "Entrywise".
std::string side_term(const Json& j);
std::string norm_term(const std::string& n);

}  // namespace ttql::coq_text
