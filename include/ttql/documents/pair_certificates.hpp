// The certificate documents of the pair's instances (docs/certificate-spec.md): the statement
// in words, the params reviewers' scripts rely on, the details a checker needs and the file
// name, built from the plain results of results/.
#pragma once
#include "ttql/documents/certificate.hpp"
#include "ttql/results/instance.hpp"

namespace ttql {

// The document of one instance of the pair (qstar, delta, prop1, prop1.chain or prop1.step).
// A qstar document's Q-table is its large member, written only with its text.
Certificate pair_certificate(const Instance& instance);

// The qstar document alone (documents/qstar_document.cpp).
Certificate qstar_certificate(const Instance& instance, const QStarOf& of);

// "P1,r2,g1" -> "P1-r2-g1": a corner or order label as a file name part.
std::string file_token(const std::string& label);

// The qstar certificate of a distinct MDP of the cube: qstar-source.json, qstar-target.json
// or, for an auxiliary MDP, qstar-<its first corner>.json (e.g. qstar-P1-r2-g1.json).
std::string qstar_file(const CubeMdpRef& mdp);

}  // namespace ttql
