// Theorem instances and their `ttql-cert/1` certificate documents (docs/certificate-spec.md).
#pragma once
#include "ttql/core/rational.hpp"

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ttql/core/interval.hpp"

namespace ttql {

using Json = nlohmann::ordered_json;  // key order is part of byte-for-byte reproducibility

inline constexpr const char* kCertFormat = "ttql-cert/1";

// One decided statement "lhs <= rhs" (or, for enclosure instances, "the value lies in lhs").
struct Instance {
  std::string theorem;   // id from docs/design.md: qstar, delta, prop1, prop1.chain, prop1.step
  Json params;           // object; the keys reviewers' scripts rely on
  std::string statement; // the claim in words
  RatInterval lhs, rhs;
  Verdict verdict = Verdict::undecided;
  Json details;          // object: terms and witness a checker needs
  // Members of `details` too large to hold for every instance at once (a 10^6 x 4 Q* grid
  // is about 1 GB as JSON): `details` holds each under its key as null, and this fills them
  // in when a document is built (certificate_json, instance_details).
  std::function<void(Json&)> large_details;
  std::string file;      // certificate file name within the output directory
};

// What every certificate says about its input and producer.
struct CertHeader {
  std::string input_sha256, pair_name;
  bool normalized = false;
};

Json rational_json(const Rational& x);        // "P/Q" string
Json interval_json(const RatInterval& x);      // {"lo": "...", "hi": "..."}

// in.details with its large members filled in.
Json instance_details(const Instance& in);

// The full certificate document of one instance.
Json certificate_json(const CertHeader& header, const Instance& instance);

// summary.json: header, `extra` members (e.g. assumptions), counts and one row per instance.
Json summary_json(const CertHeader& header, const std::vector<Instance>& instances, const Json& extra);

// Serialisation used for every file written: 1-space indent, trailing newline.
std::string dump_document(const Json& j);

}  // namespace ttql
