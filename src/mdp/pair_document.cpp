#include "ttql/mdp/pair_document.hpp"

#include <cstdio>
#include <sstream>

#include "ttql/core/rational.hpp"

namespace ttql {
namespace {

std::string number_text(const Rational& q) {
  Integer d = denominator(q);
  while (mpz_divisible_ui_p(d.backend().data(), 2)) d /= 2;
  while (mpz_divisible_ui_p(d.backend().data(), 5)) d /= 5;
  return d == 1 ? to_decimal_string(q) : "\"" + to_rational_string(q) + "\"";
}

std::string escaped(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    }
  }
  return out;
}

}  // namespace

void write_mdp_object(std::ostream& o, const Mdp& m) {
  o << "{\"gamma\": " << number_text(m.gamma) << ",\n  \"reward\": [";
  for (std::size_t s = 0; s < m.states; ++s) {
    o << (s ? ",\n   [" : "\n   [");
    for (std::size_t a = 0; a < m.choices(s); ++a) o << (a ? ", " : "") << number_text(m.reward[s * m.actions + a]);
    o << "]";
  }
  o << "],\n  \"transition\": [";
  for (std::size_t s = 0; s < m.states; ++s) {
    o << (s ? ",\n   [" : "\n   [");
    for (std::size_t a = 0; a < m.choices(s); ++a) {
      o << (a ? ", {" : "{");
      bool first = true;
      for (const auto& t : m.rows[s * m.actions + a]) {
        o << (first ? "" : ", ") << "\"" << t.next << "\": " << number_text(t.probability.value());
        first = false;
      }
      o << "}";
    }
    o << "]";
  }
  o << "]}";
}

std::string pair_document(const MdpPair& pair) {
  std::ostringstream doc;
  doc << "{\"format\": \"ttql-mdp-pair/1\"";
  if (!pair.name.empty()) doc << ", \"name\": \"" << escaped(pair.name) << "\"";
  doc << ",\n \"source\": ";
  write_mdp_object(doc, pair.source);
  doc << ",\n \"target\": ";
  write_mdp_object(doc, pair.target);
  doc << "\n}\n";
  return doc.str();
}

}  // namespace ttql
