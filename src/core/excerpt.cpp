#include "ttql/core/excerpt.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace ttql {
namespace {

// The length of the UTF-8 sequence at text[i] (RFC 3629: no overlong form, no surrogate,
// nothing above U+10FFFF), or 0 if none starts there.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xbf;  // the range of the second byte
  if (b < 0x80) return 1;
  if (b >= 0xc2 && b <= 0xdf) n = 2;
  else if (b >= 0xe0 && b <= 0xef) n = 3, lo = b == 0xe0 ? 0xa0 : 0x80, hi = b == 0xed ? 0x9f : 0xbf;
  else if (b >= 0xf0 && b <= 0xf4) n = 4, lo = b == 0xf0 ? 0x90 : 0x80, hi = b == 0xf4 ? 0x8f : 0xbf;
  else return 0;
  if (i + n > text.size() || byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return 0;
  return n;
}

// The code point of a valid sequence of `n` bytes at text[i].
unsigned code_point(std::string_view text, std::size_t i, std::size_t n) {
  static constexpr unsigned kLeadMask[] = {0, 0x7f, 0x1f, 0x0f, 0x07};
  unsigned c = static_cast<unsigned char>(text[i]) & kLeadMask[n];
  for (std::size_t k = 1; k < n; ++k) c = (c << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3f);
  return c;
}

// Characters a terminal would act on or hide: C0, DEL, C1, and the bidirectional controls.
bool invisible(unsigned c) {
  return c < 0x20 || (c >= 0x7f && c < 0xa0) || (c >= 0x202a && c <= 0x202e) || (c >= 0x2066 && c <= 0x2069) ||
         c == 0x2028 || c == 0x2029;
}

// The shown form of the character (n bytes at text[i]; n = 0: one byte that is no UTF-8).
std::string shown(std::string_view text, std::size_t i, std::size_t n, char quote) {
  char buf[12];
  if (n == 0) {
    std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(text[i]));
    return buf;
  }
  const unsigned c = code_point(text, i, n);
  if (!invisible(c)) {
    if (c == '\\' || (quote != '\0' && c == static_cast<unsigned char>(quote))) return std::string{'\\', text[i]};
    return std::string(text.substr(i, n));
  }
  switch (c) {
    case '\n': return "\\n";
    case '\r': return "\\r";
    case '\t': return "\\t";
    default: std::snprintf(buf, sizeof buf, "\\u%04x", c); return buf;
  }
}

// The shown text of the first max_chars characters, and the whole text's length in
// characters if that is not all of it.
std::pair<std::string, std::size_t> cut(std::string_view text, std::size_t max_chars, char quote) {
  std::string out;
  std::size_t chars = 0, i = 0;
  while (i < text.size()) {
    const std::size_t n = utf8_length(text, i);
    const std::string piece = shown(text, i, n, quote);
    const std::size_t width = piece[0] == '\\' ? piece.size() : 1;
    if (chars + width > max_chars) break;  // never half an escape
    out += piece;
    chars += width;
    i += n == 0 ? 1 : n;
  }
  if (i == text.size()) return {out, 0};
  std::size_t total = 0;
  for (std::size_t k = 0; k < text.size(); ++total) k += std::max<std::size_t>(1, utf8_length(text, k));
  return {out, total};
}

}  // namespace

std::string excerpt(std::string_view text, std::size_t max_chars, char quote) {
  auto [body, total] = cut(text, max_chars, quote);
  return total == 0 ? body : body + "... (" + std::to_string(total) + " characters)";
}

std::string quote_text(std::string_view text, char quote, std::size_t max_chars) {
  auto [body, total] = cut(text, max_chars, quote);
  const std::string q(1, quote);
  return total == 0 ? q + body + q : q + body + "..." + q + " (" + std::to_string(total) + " characters)";
}

}  // namespace ttql
