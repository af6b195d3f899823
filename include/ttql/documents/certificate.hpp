// The `ttql-cert/1` certificate documents of decided instances (docs/certificate-spec.md).
#pragma once
#include "ttql/core/rational.hpp"

#include <functional>
#include <string>
#include <vector>

#include "ttql/core/interval.hpp"
#include "ttql/core/json.hpp"

namespace ttql {

inline constexpr const char* kCertFormat = "ttql-cert/1";

// The document of one decided statement "lhs <= rhs" (or, for enclosure instances, "the
// value lies in lhs"), as written and as read back (coq/coq_regenerate).
struct Certificate {
  std::string theorem;   // id from docs/design.md: qstar, delta, prop1, prop1.chain, prop1.step
  Json params;           // object; the keys reviewers' scripts rely on
  std::string statement; // the claim in words
  RatInterval lhs, rhs;
  Verdict verdict = Verdict::undecided;
  Json details;          // object: terms and witness a checker needs
  // A member of `details` too large to hold for every instance at once (a 10^6 x 4 Q* grid is
  // about 1 GB as JSON, 400 MB as text): `details` holds it as null under `large_key`, and
  // `large_text` appends its value as dump_document prints a certificate's top-level member.
  std::string large_key;
  std::function<void(std::string&)> large_text;
  std::string file;      // certificate file name within the output directory
};

// What every certificate says about its input and producer.
struct CertHeader {
  std::string input_sha256, pair_name;
  bool normalized = false;
};

Json rational_json(const Rational& x);        // "P/Q" string
Json interval_json(const RatInterval& x);      // {"lo": "...", "hi": "..."}

// c.details with its large member filled in (parsed from its text: for small instances).
Json certificate_details(const Certificate& c);

// The certificate document of one instance, its large member left null.
Json certificate_json(const CertHeader& header, const Certificate& certificate);

// The certificate file's text: dump_document(certificate_json(...)) with the large member's
// text in place of its null.
std::string certificate_text(const CertHeader& header, const Certificate& certificate);

// summary.json: header, `extra` members (e.g. assumptions), counts and one row per instance.
Json summary_json(const CertHeader& header, const std::vector<Certificate>& certificates, const Json& extra);

// Serialisation used for every file written: 1-space indent, trailing newline.
std::string dump_document(const Json& j);

}  // namespace ttql
