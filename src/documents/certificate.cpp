#include "ttql/documents/certificate.hpp"

#include "ttql/core/rational.hpp"

#include <stdexcept>

namespace ttql {

Json rational_json(const Rational& x) { return to_rational_string(x); }

Json interval_json(const RatInterval& x) { return Json{{"lo", rational_json(x.lo)}, {"hi", rational_json(x.hi)}}; }

namespace {
Json header_json(const CertHeader& h) {
  return Json{{"sha256", h.input_sha256}, {"name", h.pair_name}, {"normalized", h.normalized}};
}
}  // namespace

Json certificate_details(const Certificate& in) {
  Json d = in.details;
  if (in.large_text) {
    std::string text;
    in.large_text(text);
    d[in.large_key] = Json::parse(text);
  }
  return d;
}

Json certificate_json(const CertHeader& header, const Certificate& in) {
  Json j;
  j["format"] = kCertFormat;
  j["tool"] = std::string("ttql-certify ") + TTQL_VERSION;
  j["input"] = header_json(header);
  j["theorem"] = in.theorem;
  j["params"] = in.params;
  j["statement"] = in.statement;
  j["lhs"] = interval_json(in.lhs);
  j["rhs"] = interval_json(in.rhs);
  j["verdict"] = verdict_name(in.verdict);
  for (const auto& [k, v] : in.details.items()) j[k] = v;
  return j;
}

std::string certificate_text(const CertHeader& header, const Certificate& in) {
  std::string doc = dump_document(certificate_json(header, in));
  if (!in.large_text) return doc;
  const std::string slot = "\n \"" + in.large_key + "\": null";  // 1-space indent: a top-level member
  const std::size_t at = doc.find(slot);
  if (at == std::string::npos) throw std::logic_error("certificate_text: no member \"" + in.large_key + "\" to fill");
  const std::size_t value = at + slot.size() - 4;  // where "null" starts
  std::string out(doc, 0, value);
  in.large_text(out);
  out.append(doc, value + 4, std::string::npos);
  return out;
}

Json summary_json(const CertHeader& header, const std::vector<Certificate>& instances, const Json& extra) {
  Json j;
  j["format"] = kCertFormat;
  j["tool"] = std::string("ttql-certify ") + TTQL_VERSION;
  j["input"] = header_json(header);
  for (const auto& [k, v] : extra.items()) j[k] = v;
  Json counts{{"holds", 0}, {"violated", 0}, {"undecided", 0}};
  Json rows = Json::array();
  for (const auto& in : instances) {
    counts[verdict_name(in.verdict)] = counts[verdict_name(in.verdict)].get<int>() + 1;
    rows.push_back(Json{{"theorem", in.theorem},
                        {"params", in.params},
                        {"verdict", verdict_name(in.verdict)},
                        {"lhs", interval_json(in.lhs)},
                        {"rhs", interval_json(in.rhs)},
                        {"file", in.file}});
  }
  j["counts"] = counts;
  j["instances"] = rows;
  return j;
}

std::string dump_document(const Json& j) { return j.dump(1) + "\n"; }

}  // namespace ttql
