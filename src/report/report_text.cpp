#include "ttql/report/report_text.hpp"

#include <cstdio>
#include <stdexcept>
#include <string_view>

#include "ttql/core/rational.hpp"
#include "ttql/core/errors.hpp"

namespace ttql {

std::string percent_encode_path(const std::string& path) {
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || std::string_view("-._~/").find(static_cast<char>(c)) != std::string_view::npos) out += static_cast<char>(c);
    else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string markdown_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      out += ' ';
      continue;
    }
    if (std::string_view("\\`*_[]<>|#").find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  auto line = [&](const std::vector<std::string>& cells) {
    TTQL_EXPECT(cells.size() <= header.size(), "a row has more cells than the header");
    std::string out = "|";
    for (std::size_t i = 0; i < header.size(); ++i) out += " " + (i < cells.size() ? cells[i] : std::string()) + " |";
    return out + "\n";
  };
  std::string out = line(header) + "|";
  for (std::size_t i = 0; i < header.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : rows) out += line(r);
  return out;
}

std::string display_outward(const RatInterval& x, int digits) {
  const RatInterval shown = outward_decimal(x, digits);
  const std::string lo = to_decimal_string(shown.lo), hi = to_decimal_string(shown.hi);
  return lo == hi ? lo : "[" + lo + ", " + hi + "]";
}

bool display_is_exact(const RatInterval& x, int digits) {
  return x.is_point() && decimal_at_most(x.lo, digits) == x.lo;
}

std::string exact_text(const RatInterval& x) {
  return x.is_point() ? to_rational_string(x.lo) : "[" + to_rational_string(x.lo) + ", " + to_rational_string(x.hi) + "]";
}

RatInterval interval_from_text(const std::string& lo, const std::string& hi) {
  std::string why;
  const auto a = parse_rational(lo, why);
  if (!a) throw std::invalid_argument("not a rational: " + quote_text(lo, '\'', 60) + " (" + why + ")");
  const auto b = parse_rational(hi, why);
  if (!b) throw std::invalid_argument("not a rational: " + quote_text(hi, '\'', 60) + " (" + why + ")");
  if (*a > *b) throw std::invalid_argument("an enclosure with lo > hi");
  return {*a, *b};
}

}  // namespace ttql
